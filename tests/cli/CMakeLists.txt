lamas_add_test(NAME lamas_cli_test SRCS lamas_cli_test.cpp DEPS lamas::test_support LABELS cli)
target_compile_definitions(lamas_cli_test PRIVATE
  LAMAS_BIN="$<TARGET_FILE:lamas>"
  LAMAS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/common/games/examples")
add_dependencies(lamas_cli_test lamas)
if(LAMAS_WITH_DDS)
  add_dependencies(lamas_cli_test lamas-walker)
endif()

# The field table and the supervisor's decisions, in process.
if(LAMAS_WITH_DDS)
  lamas_add_test(NAME lamas_cli_unit_test SRCS run_config_test.cpp supervision_test.cpp DEPS lamas_cli)
endif()
