#!/bin/bash
# End-to-end: `c2f run TREE --backend mg400` against fake_mg400_server on loopback.
#   run_mg400_e2e.sh C2F FAKE_SERVER TREE_DIR WORK_DIR
# 1. three MoveTo nodes: SUCCESS, and the controller's command stream is exactly
#    RobotMode, EnableRobot, SpeedFactor, GetPose, one MovL per move, ..., DisableRobot;
# 2. an alarm during a move: FAILURE, trial status 'fault' in the database with the reason,
#    and the controller received ResetRobot after the alarm.
set -u
c2f=$1 fake=$2 trees=$3 work=$4
mkdir -p "$work"
fail() { echo "FAIL: $*"; [ -n "${fake_pid:-}" ] && kill "$fake_pid" 2>/dev/null; exit 1; }

start_fake() {  # args: fake options; sets fake_pid, ports
  rm -f "$work/fake.out" "$work/fake.err"
  "$fake" "$@" >"$work/fake.out" 2>"$work/fake.err" &
  fake_pid=$!
  for _ in $(seq 1 200); do [ -s "$work/fake.out" ] && break; sleep 0.02; done
  read -r _ dport _ mport _ fport <"$work/fake.out" || fail "fake server did not start"
  ports=(--ip 127.0.0.1 --dashboard-port "$dport" --motion-port "$mport" --feedback-port "$fport")
}

# 1. A tree of MoveTo nodes.
start_fake 4
out=$(timeout 20 "$c2f" run "$trees/move_to_tree.xml" --backend mg400 "${ports[@]}" --no-db --json) \
  || fail "c2f run exited $?: $out"
echo "$out"
echo "$out" | grep -q '"status":"SUCCESS"' || fail "tree did not succeed"
wait "$fake_pid"; fake_pid=
received=$(grep '^received:' "$work/fake.err" | sed 's/^received: //')
expected="dashboard RobotMode()
dashboard EnableRobot()
dashboard SpeedFactor(100)
dashboard GetPose()
motion MovL(320,10,140,0,SpeedL=10)
motion MovL(320,-10,140,10,SpeedL=5)
motion MovL(300,0,150,0,SpeedL=10)
dashboard DisableRobot()"
# Stops sent by the skills between moves (ResetRobot on success) would show up here too.
[ "$received" = "$expected" ] || fail "command stream differs:
--- expected
$expected
--- received
$received"

# 2. An alarm 300 ms into a 5 s move.
rm -f "$work/trials.db"
start_fake 6 --alarm-after-first-move-ms 300
out=$(timeout 20 "$c2f" run "$trees/slow_move_tree.xml" --backend mg400 "${ports[@]}" --db "$work/trials.db" --json)
code=$?
echo "$out"
[ "$code" = 1 ] || fail "expected exit 1 after a fault, got $code"
echo "$out" | grep -q '"trial_status":"fault"' || fail "trial not marked fault"
echo "$out" | grep -q 'robot in alarm: ROBOT_MODE_ERROR (9)' || fail "reason missing"
wait "$fake_pid"; fake_pid=
sed -n '/alarm raised/,$p' "$work/fake.err" | grep -q '^received: dashboard ResetRobot()' || fail "no stop after the alarm"
trials=$("$c2f" db trials --db "$work/trials.db" 2>&1)
echo "$trials"
echo "$trials" | grep -q fault || fail "database has no fault trial"
echo "PASS"
