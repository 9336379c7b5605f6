lamas_add_test(NAME eval_test SRCS evaluation_test.cpp nash_path_test.cpp DEPS lamas::eval)
