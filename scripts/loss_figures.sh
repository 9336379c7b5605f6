#!/usr/bin/env bash
# The loss figures of docs/dds-figures.md (issue 10, item 6): the main job
# (scripts/run.sh: GG1, proposed, lockstep, 2 walkers) under 0, 1, 5, 10 and
# 20% loss, and on the default profile, as a markdown table on stdout. A
# benchmark, not a test. Each percentage is a temporary copy of
# deploy/profiles/lossy-10.xml with its lamas.loss_percent property set (0:
# the same test transport, dropping nothing). Every number comes from the
# launch's --json summary; "table" says whether its table_sha256 equals the
# in-process run's.
# Usage: scripts/loss_figures.sh [build dir=build]
#   LAMAS_LOSS_EPISODES=1000   episodes per run (the main job's)
#   LAMAS_LOSS_PERCENTS="0 1 5 10 20"
#   LAMAS_FIGURES_DOMAIN=171   the DDS domain of the runs
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
episodes=${LAMAS_LOSS_EPISODES:-1000}
percents=${LAMAS_LOSS_PERCENTS:-0 1 5 10 20}
domain=${LAMAS_FIGURES_DOMAIN:-171}
template=deploy/profiles/lossy-10.xml
run=(--game gg1 --algorithm proposed --episodes "$episodes" --seed 1 --a 0.05 --b 0 --K 1 --dummies max)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A copy of the template whose loss property holds $1 percent.
profile() {
  local file="$work/lossy-$1.xml"
  sed "s|<value>10</value>|<value>$1</value>|" "$template" >"$file"
  [[ $(grep -c "<value>$1</value>" "$file") == 1 ]] || { echo "loss_figures.sh: $template has no single <value>10</value>" >&2; exit 1; }
  echo "$file"
}

in_process=$("$bin/lamas" train "${run[@]}" --runs 1 --quiet --json)
sha=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["table_sha256"])' "$in_process")

row() {  # label [launch flags...]
  local label=$1
  shift
  local summary code=0
  summary=$("$bin/lamas" launch "${run[@]}" --walkers 2 --mode lockstep --json --quiet --domain "$domain" "$@") || code=$?
  if [[ $code != 0 ]]; then  # the other rows still get measured
    echo "| $label | the launch exited with code $code (its error is on stderr) | | | | | |"
    return
  fi
  python3 - "$label" "$sha" "$summary" <<'PY'
import json, sys
label, sha, d = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
n = d["dds"]
print("| %s | %d | %.1f | %.0f | %.2f | %.2f | %s |" % (
    label, n["steps"], d["wall_seconds"], n["steps_per_second"], n["agent_round_trip_us_p50"] / 1000,
    n["agent_round_trip_us_p99"] / 1000, "in-process" if d["table_sha256"] == sha else "DIFFERS"))
PY
}

echo "GG1, proposed, lockstep, 2 walkers, $episodes episodes, seed 1 ($(date -u '+%Y-%m-%d %H:%M') UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
echo
echo "| loss | steps | wall s | steps/s | agent round trip p50 ms | p99 ms | table |"
echo "|---|---|---|---|---|---|---|"
row "default profile (loopback.xml)"
for p in $percents; do row "$p%" --dds-profile "$(profile "$p")"; done
