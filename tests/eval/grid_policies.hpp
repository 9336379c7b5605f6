// File: grid_policies.hpp
// Joint policies for the Hu & Wellman grid games written as one move per cell and
// agent, the way H&W's Table 3 lists them ("(0 any) Up, (3 any) Right, ...").
//
// Example:
//   const GamePtr gg1 = MakeGG1();
//   JointPolicy p = CellPolicy(*gg1, {kGG1Agent1, kGG1Agent2});
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "common/eval/policy.hpp"
#include "common/games/grid_game.hpp"

namespace lamas::testing {

using CellMoves = std::vector<Move>;  // one move per cell 0..8 (cells 6 7 8 / 3 4 5 / 0 1 2)

inline constexpr Move L = Move::kLeft;
inline constexpr Move R = Move::kRight;
inline constexpr Move D = Move::kDown;
inline constexpr Move U = Move::kUp;

// GG1, H&W Table 3: agent 1 goes 0 -> 3 -> 4 -> 5 -> 8 ...
inline const CellMoves kGG1Agent1 = {U, U, U, R, R, U, R, R, L};
// ... while agent 2 goes 2 -> 5 -> 8 -> 7 -> 6, always a step ahead of it.
inline const CellMoves kGG1Agent2 = {U, L, U, U, L, U, R, L, L};
// GG2: the centre path (0 -> 1 -> 4 -> 7, or 2 -> 1 -> 4 -> 7) and the barrier
// path (0 -> 3 -> 6 -> 7, or 2 -> 5 -> 8 -> 7), for either agent.
inline const CellMoves kGG2Centre = {R, U, L, U, U, U, R, L, L};
inline const CellMoves kGG2Barrier = {U, U, U, U, U, U, R, L, L};

inline JointPolicy CellPolicy(const GridGame& game, const std::vector<CellMoves>& moves) {
  JointPolicy policy(game.num_states(), game.num_agents());
  for (StateId s : NonTerminalStates(game)) {
    const std::vector<int> cells = game.positions(s);
    for (int i = 0; i < game.num_agents(); ++i) {
      const std::vector<Move> legal = game.legal_moves(s, i);
      const auto it = std::find(legal.begin(), legal.end(), moves[i][cells[i]]);
      if (it == legal.end()) {
        throw std::logic_error("cell policy: illegal move in " + game.state_name(s));
      }
      policy.set_action(s, i, static_cast<int>(it - legal.begin()));
    }
  }
  return policy;
}

inline JointPolicy CellPolicy(const GamePtr& game, const std::vector<CellMoves>& moves) {
  return CellPolicy(dynamic_cast<const GridGame&>(*game), moves);
}

}  // namespace lamas::testing
