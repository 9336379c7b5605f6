#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh) and runs the main job on the embedded local
# default: the proposed algorithm on Hu & Wellman's Grid Game 1, 20 runs of 1000
# episodes, outputs in out/gg1 (summary.json, episodes.csv, policy.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${LAMAS_BUILD_DIR:-build}
"$build_dir/bin/lamas" train --game gg1 --algorithm proposed --episodes 1000 --runs 20 --seed 1 \
  --a 0.05 --b 0 --K 1 --dummies max --out out/gg1 --json "$@"
echo "outputs: out/gg1 (summary.json, episodes.csv, policy.txt)" >&2
