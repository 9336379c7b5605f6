#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh) and runs the main job on the embedded local
# default: the whole networked topology (store, referee, two real agents, two dummy
# walkers as separate processes over DDS on the loopback profile) learning Hu &
# Wellman's Grid Game 1 with the proposed algorithm, lockstep, 1000 episodes, then the
# same run in process to show that both end with the same probability table.
# Outputs: out/gg1 (summary.json with the DDS figures, episodes.csv, policy.txt, logs/).
# Extra arguments go to `lamas launch`, e.g. `scripts/run.sh --mode async --walkers 4`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
bin=${LAMAS_BUILD_DIR:-build}/bin
run=(--game gg1 --algorithm proposed --episodes 1000 --seed 1 --a 0.05 --b 0 --K 1 --dummies max)
"$bin/lamas" launch "${run[@]}" --walkers 2 --mode lockstep --out out/gg1 --json "$@"
in_process=$("$bin/lamas" train "${run[@]}" --runs 1 --quiet --json --out out/gg1-in-process)
echo "in-process table_sha256: $(sed -n 's/.*"table_sha256":"\([0-9a-f]*\)".*/\1/p' <<<"$in_process")" >&2
echo "outputs: out/gg1 (summary.json, episodes.csv, policy.txt, logs/)" >&2
