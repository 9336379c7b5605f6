# Tests are added here as they land.
lamas_add_test(NAME game_validation_test SRCS game_validation_test.cpp DEPS lamas::games)
lamas_add_test(NAME matrix_games_test SRCS matrix_games_test.cpp DEPS lamas::games)
lamas_add_test(NAME game_file_test SRCS game_file_test.cpp DEPS lamas::games)
target_compile_definitions(game_file_test PRIVATE LAMAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lamas_add_test(NAME registry_test SRCS registry_test.cpp DEPS lamas::games)
target_compile_definitions(registry_test PRIVATE LAMAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lamas_add_test(NAME grid_game_test SRCS grid_game_test.cpp DEPS lamas::games)
lamas_add_test(NAME grid_games_test SRCS grid_games_test.cpp DEPS lamas::games)
