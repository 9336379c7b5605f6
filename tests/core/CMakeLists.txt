lamas_add_test(NAME core_test SRCS sha256_test.cpp counter_rng_test.cpp thread_team_test.cpp number_text_test.cpp DEPS lamas::core)
