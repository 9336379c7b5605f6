# The lamas CLI: a thin layer of CLI11 subcommands over common/.
add_library(lamas_cli STATIC run_flags.cpp cli_words.cpp train_summary.cpp train_command.cpp evaluate_command.cpp games_command.cpp
  reproduce_command.cpp reproduce_summary.cpp)
lamas_target_defaults(lamas_cli)
target_link_libraries(lamas_cli PUBLIC lamas::experiments lamas::reproduce lamas::cli_checks CLI11::CLI11)

if(LAMAS_WITH_DDS)
  # The networked system's commands (launch, monitor) over common/net.
  target_sources(lamas_cli PRIVATE launch_command.cpp launch_checks.cpp launch_resume.cpp launch_summary.cpp launch_metrics.cpp monitor_command.cpp simulate_command.cpp)
  target_link_libraries(lamas_cli PUBLIC lamas::net lamas::sim)
  target_compile_definitions(lamas_cli PUBLIC LAMAS_WITH_DDS=1)
endif()

add_executable(lamas main.cpp)
lamas_target_defaults(lamas)
target_link_libraries(lamas PRIVATE lamas_cli)
target_compile_definitions(lamas PRIVATE LAMAS_VERSION="${PROJECT_VERSION}")
