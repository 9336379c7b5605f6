lamas_add_library(NAME games
  SRCS
    grid_game.cpp
    grid_games.cpp
    scaling_games.cpp
    grid_layout.cpp
    grid_spec_check.cpp
    tabular_game.cpp
    game_validation.cpp
    game_file.cpp
    matrix_games.cpp
    registry.cpp
  DEPS lamas::core lamas::proto)
