lamas_add_library(NAME automata
  SRCS s_model.cpp reinforcement.cpp probability_table.cpp entropy.cpp portable_math.cpp
  DEPS lamas::core)
