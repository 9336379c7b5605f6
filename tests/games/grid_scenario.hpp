// File: grid_scenario.hpp
// Helpers for ASCII grid scenario tests: a layout literal, a state given by cells,
// a joint action given by named moves, and the outcomes to compare with a board.
//
// Example:
//   const auto game = Grid("b . a\nA . B\n");
//   const auto out = Play(*game, game->start_state(), {Move::kRight, Move::kLeft});
//   EXPECT_EQ(game->render(out[0].next), "b . a\n1 . 2\n");
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "common/games/grid_game.hpp"

namespace lamas {

inline std::shared_ptr<const GridGame> Grid(const std::string& layout) {
  return std::make_shared<const GridGame>(ParseGridLayout(layout));
}

inline std::shared_ptr<const GridGame> AsGrid(const GamePtr& game) {
  auto grid = std::dynamic_pointer_cast<const GridGame>(game);
  EXPECT_NE(grid, nullptr) << "not a grid game";
  return grid;
}

// The state where agent i stands on cells[i]; fails the test if there is none.
inline StateId At(const GridGame& game, const std::vector<int>& cells) {
  const StateId s = game.state_of(cells);
  EXPECT_NE(s, kNoState) << "no state for these cells";
  return s;
}

// The local actions of the named moves in state s; each move must be legal.
inline std::vector<int> Joint(const GridGame& game, StateId s, const std::vector<Move>& moves) {
  std::vector<int> joint;
  for (int i = 0; i < int(moves.size()); ++i) {
    const std::vector<Move> legal = game.legal_moves(s, i);
    const auto it = std::find(legal.begin(), legal.end(), moves[i]);
    EXPECT_NE(it, legal.end()) << MoveName(moves[i]) << " is not legal for agent " << i + 1;
    joint.push_back(int(it - legal.begin()));
  }
  return joint;
}

// Every outcome of the named joint move from state s.
inline std::vector<Outcome> Play(const GridGame& game, StateId s, const std::vector<Move>& moves) {
  std::vector<Outcome> out;
  game.outcomes(s, Joint(game, s, moves), out);
  return out;
}

}  // namespace lamas
