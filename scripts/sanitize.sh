#!/usr/bin/env bash
# Builds lamas with AddressSanitizer and UndefinedBehaviorSanitizer (gcc,
# -DLAMAS_SANITIZE=ON) into build-asan and runs the test suite there. Every
# sanitizer report is fatal (the process aborts, so its test fails), leaks
# included. Extra arguments go to ctest:
#   scripts/sanitize.sh -L unit          # one label (unit, cli, dds, ...)
#   scripts/sanitize.sh -R persistence   # tests matching a pattern
# LAMAS_ASAN_BUILD_DIR (default build-asan), LAMAS_JOBS, LAMAS_TEST_JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${LAMAS_ASAN_BUILD_DIR:-build-asan}
# new_delete_type_mismatch=0: Debian's libfastrtps 2.9.1 itself deletes its
# StatisticsReaderImpl through an RTPSReader pointer of another size (reported
# from ~RTPSReader on every participant teardown), so that one check is off;
# every other ASan and UBSan check stays fatal.
# The options are exported before the build too: gtest discovery runs the test
# binaries at build time.
export ASAN_OPTIONS="new_delete_type_mismatch=0:abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_init_order=1:check_initialization_order=1:detect_stack_use_after_return=1:print_summary=1"
# scripts/lsan.supp: the one third-party leak (OpenSSL objects inside Fast DDS's
# security plugin), nothing of ours.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1:print_summary=1"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAMAS_SANITIZE=ON >/dev/null
cmake --build "$build_dir" -j"${LAMAS_JOBS:-2}"
ctest --test-dir "$build_dir" --output-on-failure -j"${LAMAS_TEST_JOBS:-2}" --timeout 1800 "$@"
