#!/usr/bin/env bash
# The cost of logging a trial to the database (issue 6: at most 5% of a trial's wall time).
# Runs trees/push_to_pose.xml on sim/scenes/push_single.xml (cuboid, initial left) for seeds
# 1..N, each seed once with `--db <temp file>` and once with `--no-db`, interleaved
# (db, no-db, db, no-db ...) so that load from other processes hits both alike. Prints the
# median and minimum of each and the overhead in percent, median- and min-based, for two clocks:
#   trial    wall_time_s from --json: the trial from start to end of ticking, which includes
#            opening/creating the database, the run row and buffering rows, but NOT end_trial()
#            (the trial's one transaction), which c2f runs after it stops that clock;
#   process  the whole `c2f run` process, timed here; its db − no-db difference is every cost
#            of logging (open, schema, buffering, the commit, closing), shown as a percentage
#            of the no-db trial wall time.
# MODE fresh (default): every db run gets a new file, so it also pays for creating the file and
# its schema. MODE append: one temp database, created by a run before the timed ones, that every
# db run appends to, as `c2f run`'s default trials.db is used.
# Exits 1 when the trial clock's median overhead is above 5% (issue 6 compares wall_time_s);
# the process line is information, not gated. Exits 2 on bad usage or a failed run.
# Usage: scripts/db-overhead.sh [path/to/c2f] [N=20] [fresh|append]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
c2f="${1:-$here/build/c2f}"
n="${2:-20}"
mode="${3:-fresh}"
command -v jq >/dev/null || { echo "needs jq" >&2; exit 2; }
[[ -x "$c2f" ]] || { echo "$c2f: not an executable c2f" >&2; exit 2; }
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "N: '$n' is not a positive integer" >&2; exit 2; }
[[ "$mode" == fresh || "$mode" == append ]] || { echo "MODE: '$mode' is not fresh or append" >&2; exit 2; }
limit_pct=5

tmp="$(mktemp -d "${TMPDIR:-/tmp}/c2f-db-overhead.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

# run_one SEED DB_ARGS... → prints "<wall_time_s> <process seconds>"
run_one() {
  local seed="$1"; shift
  local start end out wall
  start="$EPOCHREALTIME"
  out="$("$c2f" run "$here/trees/push_to_pose.xml" --backend sim --scene "$here/sim/scenes/push_single.xml" \
           --object cuboid --initial left --seed "$seed" --json "$@" 2>"$tmp/stderr")" || true
  end="$EPOCHREALTIME"
  wall="$(jq -r '.wall_time_s // empty' <<<"$out" 2>/dev/null || true)"
  if [[ -z "$wall" ]]; then
    echo "seed $seed $*: no wall_time_s in c2f's --json output:" >&2
    cat "$tmp/stderr" >&2
    exit 2
  fi
  awk -v w="$wall" -v s="$start" -v e="$end" 'BEGIN { printf "%.6f %.6f\n", w, e - s }'
}

: >"$tmp/db.txt"; : >"$tmp/nodb.txt"
db_file="$tmp/trials.db"
[[ "$mode" == append ]] && run_one 0 --db "$db_file" >/dev/null  # creates the file, untimed
for seed in $(seq 1 "$n"); do
  run_one "$seed" --db "$db_file" >>"$tmp/db.txt"
  [[ -s "$db_file" ]] || { echo "seed $seed: --db $db_file was not written" >&2; exit 2; }
  [[ "$mode" == fresh ]] && rm -f "$db_file" "$db_file-wal" "$db_file-shm"
  run_one "$seed" --no-db >>"$tmp/nodb.txt"
done
if [[ "$mode" == append ]] && command -v sqlite3 >/dev/null; then
  trials="$(sqlite3 "$db_file" 'SELECT count(*) FROM trials')"
  [[ "$trials" == $((n + 1)) ]] || { echo "$db_file: $trials trials, expected $((n + 1))" >&2; exit 2; }
fi

# stats FILE COLUMN → "<median> <min>"
stats() {
  cut -d' ' -f"$2" "$1" | sort -g | awk '{ v[NR] = $1 } END {
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.6f %.6f\n", m, v[1] }'
}
read -r trial_db_med trial_db_min < <(stats "$tmp/db.txt" 1)
read -r trial_no_med trial_no_min < <(stats "$tmp/nodb.txt" 1)
read -r proc_db_med proc_db_min < <(stats "$tmp/db.txt" 2)
read -r proc_no_med proc_no_min < <(stats "$tmp/nodb.txt" 2)

printf 'c2f: %s   runs: %d x (--db, --no-db), interleaved   db file: %s   load: %s\n' "$c2f" "$n" "$mode" \
       "$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
awk -v td="$trial_db_med" -v tdn="$trial_db_min" -v tn="$trial_no_med" -v tnn="$trial_no_min" \
    -v pd="$proc_db_med" -v pdn="$proc_db_min" -v pn="$proc_no_med" -v pnn="$proc_no_min" -v lim="$limit_pct" 'BEGIN {
  printf "%-8s %12s %12s %12s %12s %10s %10s\n", "clock", "db med s", "no-db med s", "db min s", "no-db min s",
         "over med", "over min"
  tm = 100 * (td - tn) / tn;  tmin = 100 * (tdn - tnn) / tnn
  # The process difference is the whole cost of logging; relate it to the trial it logs.
  pm = 100 * (pd - pn) / tn;  pmin = 100 * (pdn - pnn) / tnn
  printf "%-8s %12.4f %12.4f %12.4f %12.4f %9.1f%% %9.1f%%\n", "trial", td, tn, tdn, tnn, tm, tmin
  printf "%-8s %12.4f %12.4f %12.4f %12.4f %9.1f%% %9.1f%%\n", "process", pd, pn, pdn, pnn, pm, pmin
  printf "(process overhead = (db - no-db process time) / no-db trial wall time)\n"
  ok = tm <= lim
  printf "trial median overhead %s %g%%\n", ok ? "within" : "ABOVE", lim
  exit ok ? 0 : 1
}'
