lamas_add_test(NAME persistence_test
  SRCS checkpoint_test.cpp checkpoint_schedule_test.cpp checkpoint_kill_test.cpp episode_log_test.cpp
       step_log_test.cpp
  DEPS lamas::persistence lamas::games)

# Write time and size of checkpoints (GG1, a large grid): figures, not a test.
add_executable(checkpoint_bench checkpoint_bench.cpp)
lamas_target_defaults(checkpoint_bench)
target_link_libraries(checkpoint_bench PRIVATE lamas::persistence lamas::games benchmark::benchmark)
