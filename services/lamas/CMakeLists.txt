# The lamas CLI: a thin layer of CLI11 subcommands over common/.
add_library(lamas_cli STATIC run_flags.cpp train_command.cpp evaluate_command.cpp games_command.cpp
  reproduce_command.cpp)
lamas_target_defaults(lamas_cli)
target_link_libraries(lamas_cli PUBLIC lamas::experiments lamas::reproduce CLI11::CLI11)

add_executable(lamas main.cpp)
lamas_target_defaults(lamas)
target_link_libraries(lamas PRIVATE lamas_cli)
