lamas_add_test(NAME baselines_test SRCS bimatrix_nash_test.cpp DEPS lamas::baselines)
