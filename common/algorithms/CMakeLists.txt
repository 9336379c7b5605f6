lamas_add_library(NAME algorithms
  SRCS run_config.cpp learner.cpp la_step.cpp outcome_cache.cpp episode_driver.cpp dummy_agents.cpp la_learner.cpp la_algorithms.cpp
  DEPS lamas::core lamas::automata)
