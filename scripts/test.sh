#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh) and runs the whole test suite:
# unit, statistical, scenario, CLI, reproduction (quick scale), multi-process DDS,
# network-namespace, recovery, bad-input and security tests. Extra arguments go
# to ctest, e.g. `scripts/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${LAMAS_BUILD_DIR:-build}
# Fast DDS leaves port files in /dev/shm even after clean exits (and segments after
# the kill -9 tests): remove the unused ones this run made, also when a test fails.
stamp=$(mktemp)
trap 'scripts/shm_clean.sh "$stamp"; rm -f "$stamp"' EXIT
ctest --test-dir "$build_dir" --output-on-failure -j"${LAMAS_TEST_JOBS:-2}" --timeout 900 "$@"
