# Benchmarks: speed and memory figures, never assertions. Not part of ctest.
add_executable(lamas_bench la_bench.cpp)
lamas_target_defaults(lamas_bench)
target_link_libraries(lamas_bench PRIVATE lamas::algorithms lamas::games benchmark::benchmark)

if(LAMAS_WITH_DDS)
  # The measured costs of the simulator's CostModel (docs/simulator.md).
  add_executable(lamas_sim_costs_bench sim_costs_bench.cpp)
  lamas_target_defaults(lamas_sim_costs_bench)
  target_link_libraries(lamas_sim_costs_bench PRIVATE lamas::protocol lamas::games benchmark::benchmark)
endif()
