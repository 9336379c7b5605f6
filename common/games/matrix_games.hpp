// File: matrix_games.hpp
// Repeated two-player matrix games as one-state Markov games: the single stage is
// played, rewards are paid, and the play returns to the same state (there is no
// terminal state; episodes end at max_steps). Built-ins: "pd" (prisoner's dilemma),
// "coordination" (pure coordination), "climbing" (Claus & Boutilier 1998),
// "pennies" (matching pennies).
#pragma once

#include <string>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas {

struct MatrixGameSpec {
  std::string name;
  std::vector<std::string> row_actions;
  std::vector<std::string> column_actions;
  // payoff[player][row * columns + column]
  std::vector<std::vector<double>> payoff;
};

const std::vector<std::string>& MatrixGameNames();
MatrixGameSpec MatrixGameSpecByName(const std::string& name);  // throws UsageError
GamePtr MakeMatrixGame(const MatrixGameSpec& spec);

}  // namespace lamas
