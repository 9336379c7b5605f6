lamas_add_test(NAME algorithms_test SRCS la_learner_test.cpp DEPS lamas::algorithms lamas::games)
