lamas_add_test(NAME baselines_test
  SRCS
    bimatrix_nash_test.cpp
    q_updates_test.cpp
    abtahi_test.cpp
    nash_q_grid_test.cpp
    composition_test.cpp
  DEPS lamas::baselines lamas::games lamas::eval)
