# Benchmarks: speed and memory figures, never assertions. Not part of ctest.
# The engine's benchmarks (portable build, as `lamas train`) and the hand-written
# limit (built for this machine, -march=native; its numbers are never results)
# live in one binary, so that scripts/bench_ratio.py measures both in one run.
add_executable(lamas_bench la_bench.cpp hand_loop_bench.cpp)
lamas_target_defaults(lamas_bench)
set_source_files_properties(hand_loop_bench.cpp PROPERTIES COMPILE_OPTIONS "-march=native")
target_link_libraries(lamas_bench PRIVATE lamas::algorithms lamas::experiments lamas::games benchmark::benchmark)

if(LAMAS_WITH_DDS)
  # The measured costs of the simulator's CostModel (docs/simulator.md).
  add_executable(lamas_sim_costs_bench sim_costs_bench.cpp)
  lamas_target_defaults(lamas_sim_costs_bench)
  target_link_libraries(lamas_sim_costs_bench PRIVATE lamas::protocol lamas::games benchmark::benchmark)
endif()
