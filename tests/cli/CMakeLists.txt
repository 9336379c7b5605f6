lamas_add_test(NAME lamas_cli_test SRCS lamas_cli_test.cpp DEPS lamas::test_support LABELS cli)
# glibc's own log2 and pow, hashed: shows whether GLIBC_TUNABLES changes glibc's choice here.
add_executable(lamas_libm_probe libm_probe.cpp)
lamas_target_defaults(lamas_libm_probe)
target_link_libraries(lamas_libm_probe PRIVATE lamas::core)
add_dependencies(lamas_cli_test lamas_libm_probe)
target_compile_definitions(lamas_cli_test PRIVATE
  LAMAS_BIN="$<TARGET_FILE:lamas>"
  LAMAS_LIBM_PROBE="$<TARGET_FILE:lamas_libm_probe>"
  LAMAS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/common/games/examples"
  LAMAS_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
add_dependencies(lamas_cli_test lamas)
if(LAMAS_WITH_DDS)
  add_dependencies(lamas_cli_test lamas-walker)
endif()

# The field table, the supervisor's decisions and the launch summary, in process.
if(LAMAS_WITH_DDS)
  lamas_add_test(NAME lamas_cli_unit_test SRCS run_config_test.cpp supervision_test.cpp launch_checks_test.cpp
    launch_summary_test.cpp
    DEPS lamas_cli lamas::test_support)
  target_compile_definitions(lamas_cli_unit_test PRIVATE LAMAS_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
endif()

# `lamas launch` and `lamas monitor` as a user meets them: the launcher's checks
# before any process starts, the summary at the end of a short real run, and
# the monitor's plain-text views.
if(LAMAS_WITH_DDS)
  lamas_add_test(NAME launch_cli_test SRCS launch_cli_test.cpp monitor_cli_test.cpp
    DEPS lamas::test_support lamas_dds_test_support lamas::net LABELS cli)
  target_compile_definitions(launch_cli_test PRIVATE
    LAMAS_BIN="$<TARGET_FILE:lamas>"
    LAMAS_PROFILES_DIR="${PROJECT_SOURCE_DIR}/deploy/profiles")
  add_dependencies(launch_cli_test lamas lamas-store lamas-referee lamas-agent lamas-walker)
endif()
