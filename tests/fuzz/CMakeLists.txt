# Fuzzing of lamas's edges (issue 5). The entry points and the regression test
# over the kept inputs are always built; the libFuzzer targets only with clang
# and LAMAS_FUZZ=ON (scripts/fuzz.sh configures that build).
add_library(lamas_fuzz_entries STATIC fuzz_entries.cpp)
lamas_target_defaults(lamas_fuzz_entries)
target_link_libraries(lamas_fuzz_entries PUBLIC lamas::persistence lamas::games)

lamas_add_test(NAME fuzz_regression_test SRCS regression_test.cpp DEPS lamas_fuzz_entries)
target_compile_definitions(fuzz_regression_test PRIVATE LAMAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Regenerates the binary seeds: (from the source root) build/bin/make_fuzz_seeds tests/fuzz/corpus
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
lamas_target_defaults(make_fuzz_seeds)
target_link_libraries(make_fuzz_seeds PRIVATE lamas::persistence lamas::games)

if(LAMAS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LAMAS_FUZZ=ON needs clang for libFuzzer: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(entry game_text game_definition grid_layout checkpoint)
    add_executable(fuzz_${entry} fuzz_main.cpp)
    lamas_target_defaults(fuzz_${entry})
    target_compile_definitions(fuzz_${entry} PRIVATE LAMAS_FUZZ_TARGET="${entry}")
    target_link_libraries(fuzz_${entry} PRIVATE lamas_fuzz_entries)
    target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
