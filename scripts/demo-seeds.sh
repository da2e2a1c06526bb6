#!/usr/bin/env bash
# The packing demo over a range of seeds: `c2f demo --seed N` for N in FIRST..LAST, one row per
# seed (status, how many objects ended inside the box, the failure reason) and the count of seeds
# with all three inside. Usage: scripts/demo-seeds.sh [FIRST] [LAST] [extra c2f demo flags...]
# e.g. scripts/demo-seeds.sh 1 50 --realism ideal. C2F overrides the binary (default build/c2f).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
c2f="${C2F:-$here/build/c2f}"
first="${1:-1}"; last="${2:-50}"; shift $(( $# < 2 ? $# : 2 ))
command -v jq >/dev/null || { echo "needs jq" >&2; exit 2; }
plot="$(mktemp --suffix=.png)"; trap 'rm -f "$plot"' EXIT
ok=0; total=0
for seed in $(seq "$first" "$last"); do
  out="$("$c2f" demo --seed "$seed" --no-db --json --plot "$plot" "$@" 2>/dev/null || true)"
  row="$(jq -r '[.status, ([.objects[] | select(.inside_box)] | length), (.objects | length),
                 (.reason // "")] | @tsv' <<<"$out" 2>/dev/null || printf 'ERROR\t0\t0\tno JSON')"
  IFS=$'\t' read -r status inside count reason <<<"$row"
  total=$((total + 1))
  [ "$status" = SUCCESS ] && [ "$inside" = "$count" ] && [ "$count" -gt 0 ] && ok=$((ok + 1))
  printf 'seed %3s  %-8s %s/%s inside  %s\n' "$seed" "$status" "$inside" "$count" "$reason"
done
echo "all objects inside the box: $ok / $total seeds"
