lamas_add_test(NAME automata_test
  SRCS s_model_test.cpp reinforcement_test.cpp probability_table_test.cpp subnormal_test.cpp
       portable_math_test.cpp
  DEPS lamas::automata)
