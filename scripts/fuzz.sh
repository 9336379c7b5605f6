#!/usr/bin/env bash
# Fuzzes lamas's input edges with libFuzzer (issue 5): the game-file parser and
# validator (game_text), the wire path of a MarkovGameDef (game_definition), the
# grid layout parser (grid_layout) and the checkpoint loader (checkpoint); see
# tests/fuzz/fuzz_entries.hpp. Builds with clang, ASan and UBSan into build-fuzz
# and runs each target for FUZZ_SECONDS (default 60) from the seeds in
# tests/fuzz/corpus/<entry>/. The growing working corpus stays in
# build-fuzz/fuzz-corpus/ (out of git). Every crash, leak, timeout or
# out-of-memory input is copied to tests/fuzz/regressions/<entry>/, where
# fuzz_regression_test replays it in the ordinary build; the script then exits 1.
#   scripts/fuzz.sh                       # all four, 60 s each
#   FUZZ_SECONDS=300 scripts/fuzz.sh checkpoint
# LAMAS_FUZZ_BUILD_DIR (default build-fuzz), LAMAS_JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."

# libFuzzer needs clang and its runtime (-fsanitize=fuzzer links
# libclang_rt.fuzzer from libclang-rt-14-dev); only this script needs them.
scripts/install_missing.sh fuzz clang libclang-rt-14-dev

build_dir=${LAMAS_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
entries=("$@")
((${#entries[@]})) || entries=(game_text game_definition grid_layout checkpoint)

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DLAMAS_FUZZ=ON -DLAMAS_SANITIZE=ON -DLAMAS_WITH_DDS=OFF >/dev/null
cmake --build "$build_dir" -j"${LAMAS_JOBS:-2}" --target "${entries[@]/#/fuzz_}"

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
findings=0
for entry in "${entries[@]}"; do
  work="$build_dir/fuzz-corpus/$entry"
  artifacts="$build_dir/fuzz-artifacts/$entry"
  log="$build_dir/fuzz-logs/$entry.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")" "tests/fuzz/regressions/$entry"
  rm -f "$artifacts"/*
  status=0
  kept=0
  "$build_dir/bin/fuzz_$entry" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$work" "tests/fuzz/corpus/$entry" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(find "$work" -type f | wc -l)
  # libFuzzer's last status line: "#N DONE cov: C ft: F corp: ..." (edges, features).
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  echo "fuzz $entry: ${seconds}s, ${execs:-?} runs, ${rate:-?} exec/s, coverage ${cov:-?} edges / ${ft:-?} features, corpus $corpus, exit $status (log $log)"
  for found in "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*; do
    [[ -e "$found" ]] || continue
    cp "$found" "tests/fuzz/regressions/$entry/"
    echo "  finding kept: tests/fuzz/regressions/$entry/$(basename "$found")"
    kept=$((kept + 1))
  done
  if ((status != 0 && kept == 0)); then
    echo "  the fuzzer failed without an artifact; see $log" >&2
    kept=1
  fi
  findings=$((findings + kept))
done
((findings == 0)) || { echo "fuzz: $findings finding(s)" >&2; exit 1; }
