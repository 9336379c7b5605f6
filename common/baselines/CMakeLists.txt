lamas_add_library(NAME baselines
  SRCS
    bimatrix_nash.cpp
    q_common.cpp
    episode_runner.cpp
    per_agent_learner.cpp
    single_q_learner.cpp
    nash_q_learner.cpp
    nash_bargaining_learner.cpp
    abtahi_learner.cpp
    paired_learner.cpp
    baseline_registry.cpp
  DEPS lamas::core lamas::automata lamas::algorithms lamas::eval Eigen3::Eigen)
