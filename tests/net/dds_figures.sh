#!/usr/bin/env bash
# The DDS figures of docs/dds-figures.md (issue 4, Figures): a benchmark, not a
# test. Every number comes from the CLIs' --json output of one session:
#   raw        lamas-dds-bench: 64-byte ping-pong RTT, reliable sample rate, batches
#   ingest     lamas launch --mode async --walker-pace 0: store updates/s, GG1 and
#              the 16x16 grid (129,542 automata), 1/2/4/8 walkers, peak RSS per process
#   lockstep   lamas launch --mode lockstep --walkers 2 on GG1: steps/s, step and
#              agent round-trip percentiles
# Usage: tests/net/dds_figures.sh [build dir=build] > figures.txt
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin
domain=${LAMAS_FIGURES_DOMAIN:-170}
grid=deploy/open16x16.grid

field() { python3 -c "import json,sys; d=json.load(sys.stdin); print($1)"; }

echo "# raw Fast DDS between two processes (lamas-dds-bench --json --seconds 3)"
"$bin/lamas-dds-bench" --json --seconds 3 --domain "$domain"
echo

launch() { "$bin/lamas" launch --json --quiet --domain "$domain" "$@"; }

# Ingest = updates the store applied / its active seconds, from its own
# summary line in OUT/logs/store.log ("applied N updates in B batches (S s, peak P/s)").
row() {  # walkers game episodes
  local out
  out=$(mktemp -d)
  launch --mode async --walker-pace 0 --walkers "$1" --game "$2" --episodes "$3" --out "$out/run" >"$out/summary.json"
  python3 - "$out" <<'PY'
import json, re, sys
out = sys.argv[1]
d = json.load(open(out + "/summary.json"))
m = re.search(r"applied (\d+) updates in (\d+) batches \(([0-9.e+]+) s, peak (\d+)/s\)",
              open(out + "/run/logs/store.log").read())
applied, batches, seconds, peak = int(m[1]), int(m[2]), float(m[3]), int(m[4])
rss = " ".join("%s=%.0f" % (k, v["peak_rss_bytes"] / 1e6) for k, v in sorted(d["processes"].items()))
print("walkers %d  applied %d in %d batches  %.1f s  ingest %.0f/s  peak %d/s  steps/s %.0f  rss MB: %s"
      % (d["dds"]["walkers_max"], applied, batches, seconds, applied / seconds, peak,
         d["dds"]["steps_per_second"], rss))
PY
  rm -rf "$out"
}

echo "# store ingest, async, uncapped walkers (lamas launch --mode async --walker-pace 0)"
for w in 1 2 4 8; do echo "gg1 $(row "$w" gg1 30)"; done
for w in 1 2 4 8; do echo "open16x16 $(row "$w" "$grid" 3)"; done
echo

echo "# lockstep GG1, 2 walkers (lamas launch --mode lockstep --walkers 2 --episodes 300)"
launch --mode lockstep --walkers 2 --game gg1 --episodes 300 | field '
"steps %d  steps/s %.0f  step p50 %.0f us p99 %.0f us  agent round trip p50 %.0f us p99 %.0f us" % (
  d["dds"]["steps"], d["dds"]["steps_per_second"], d["dds"]["step_us_p50"], d["dds"]["step_us_p99"],
  d["dds"]["agent_round_trip_us_p50"], d["dds"]["agent_round_trip_us_p99"])'
