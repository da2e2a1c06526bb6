#!/usr/bin/env bash
# The skills' acceptance run (issue 5): trees/push_to_pose.xml on sim/scenes/push_single.xml for
# cuboid, hexagon and octagon x the scene's three initial positions x seeds 1-5 (45 trials).
# Prints one row per trial and a summary; passes when every trial succeeds with |err x|, |err y|
# <= 3 mm and |err theta| <= 2 deg. Usage: scripts/skill-acceptance.sh [path/to/c2f] [tree]
# The profile is the scene's (realistic) unless REALISM=ideal|realistic is set in the environment,
# e.g. REALISM=ideal scripts/skill-acceptance.sh.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
c2f="${1:-$here/build/c2f}"
tree="${2:-$here/trees/push_to_pose.xml}"
scene="$here/sim/scenes/push_single.xml"
realism=(); [ -n "${REALISM:-}" ] && realism=(--realism "$REALISM")
command -v jq >/dev/null || { echo "needs jq" >&2; exit 2; }
printf '%-8s %-7s %4s  %-8s %8s %8s %9s %8s %6s\n' object initial seed status err_x_mm err_y_mm err_th_deg sim/wall ok
pass=0; total=0; worst_xy=0; worst_th=0
for object in cuboid hexagon octagon; do
  for initial in left centre right; do
    for seed in 1 2 3 4 5; do
      out="$("$c2f" run "$tree" --backend sim --scene "$scene" --object "$object" --initial "$initial" \
               --seed "$seed" "${realism[@]}" --no-db --json 2>/dev/null || true)"
      row="$(jq -r '[.status, (.objects[0].err_x_mm // "nan"), (.objects[0].err_y_mm // "nan"),
                     (.objects[0].err_theta_deg // 0), (.sim_time_s / .wall_time_s), (.reason // "")] | @tsv' <<<"$out" 2>/dev/null || echo "ERROR")"
      IFS=$'\t' read -r status ex ey et ratio reason <<<"$row"
      ok="$(awk -v s="$status" -v x="$ex" -v y="$ey" -v t="$et" 'BEGIN {
              print (s == "SUCCESS" && x+0 == x && (x<0?-x:x) <= 3 && (y<0?-y:y) <= 3 && (t<0?-t:t) <= 2) ? "yes" : "NO" }')"
      total=$((total + 1)); [ "$ok" = yes ] && pass=$((pass + 1))
      printf '%-8s %-7s %4s  %-8s %8.2f %8.2f %9.2f %7.0fx %6s %s\n' "$object" "$initial" "$seed" "$status" \
             "$ex" "$ey" "$et" "$ratio" "$ok" "$reason"
    done
  done
done
echo "passed $pass / $total (realism: ${REALISM:-as the scene says})"
[ "$pass" -eq "$total" ]
