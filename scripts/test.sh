#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh) and runs the whole test suite:
# unit, statistical, scenario, CLI, reproduction (quick scale) and multi-process
# DDS tests. Extra arguments go to ctest, e.g. `scripts/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${LAMAS_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j"${LAMAS_TEST_JOBS:-2}" --timeout 900 "$@"
