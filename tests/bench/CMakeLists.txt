# Benchmarks: speed and memory figures, never assertions. Not part of ctest.
add_executable(lamas_bench la_bench.cpp)
lamas_target_defaults(lamas_bench)
target_link_libraries(lamas_bench PRIVATE lamas::algorithms lamas::games benchmark::benchmark)
