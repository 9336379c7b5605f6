lamas_add_test(NAME algorithms_test SRCS la_learner_test.cpp la_learner_reference_test.cpp outcome_cache_test.cpp DEPS lamas::algorithms lamas::games)
