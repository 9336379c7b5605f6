add_library(lamas_test_support STATIC command_runner.cpp)
lamas_target_defaults(lamas_test_support)
add_library(lamas::test_support ALIAS lamas_test_support)
