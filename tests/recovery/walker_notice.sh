#!/bin/bash
# Figure, not a test (docs/reliability-figures.md): the time from SIGKILL of a
# walker to the store dropping it (its "1 walker(s)" reassignment log line),
# three kills on one lockstep GG1 run. Usage:
#   tests/recovery/walker_notice.sh BUILD_BIN_DIR DOMAIN [WALKER_TIMEOUT_MS]
# Starts its processes by pid and stops exactly those at the end.
set -u
B=$1; D=$2; WT=${3:-1000}
DIR=$(mktemp -d /tmp/lamas-walker-notice-XXXXXX); cd "$DIR"
$B/lamas-store --domain $D --verbose --walker-timeout-ms $WT > store.log 2>&1 & S=$!
$B/lamas-referee --domain $D --mode lockstep --wait-walkers 2 --game gg1 --seed 3 --episodes 3000 --quiet > referee.log 2>&1 & R=$!
$B/lamas-agent --domain $D --agent 0 > a0.log 2>&1 & A0=$!
$B/lamas-agent --domain $D --agent 1 > a1.log 2>&1 & A1=$!
$B/lamas-walker --domain $D > w1.log 2>&1 & W1=$!
$B/lamas-walker --domain $D > w0.log 2>&1 & W0=$!
trap 'kill $S $R $A0 $A1 $W1 $W0 2>/dev/null; wait 2>/dev/null; rm -rf "$DIR"' EXIT
sleep 4
for i in 1 2 3; do
  n0=$(grep -c "1 walker" store.log); t0=$(date +%s.%N); kill -9 $W0
  for k in $(seq 1 500); do [ "$(grep -c "1 walker" store.log)" -gt "$n0" ] && break; sleep 0.01; done
  t1=$(date +%s.%N)
  echo "walker-timeout-ms $WT: walker SIGKILL -> store drops it: $(echo "$t1 - $t0" | bc) s"
  $B/lamas-walker --domain $D > w0.$i.log 2>&1 & W0=$!
  sleep 3
done
