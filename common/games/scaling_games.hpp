// File: scaling_games.hpp
// Games beyond the seed paper's 3x3 grids, for the scaling study (issue 13):
// * corner grids: size x size with Hu & Wellman's rules (grid_game.hpp: collision
//   bounce, goal reward 100, collision -1). Agent 1 starts bottom-left and heads
//   for the top-right corner, agent 2 starts bottom-right and heads for the
//   top-left corner (GG1 is CornerGridLayout(3, 2)). A third agent starts at the
//   bottom, second cell from the left, and heads for the top row, second cell from
//   the right, so it crosses both.
// * random general-sum Markov games: every (state, joint action) has
//   `outcomes` distinct uniformly drawn next states with random probabilities and
//   one reward per agent uniform in [0, 1]; no terminal states (episodes end at
//   --max-steps). A pure function of the spec, seed included, built as a
//   MarkovGameDef so it can be written in the game-file format (ToText).
//
// Example:
//   GamePtr grid5 = MakeCornerGrid(5, 2);                       // "grid5"
//   GamePtr random = MakeRandomGame(RandomGameSpec{.seed = 7});  // "random50"
#pragma once

#include <cstdint>
#include <string>

#include "common/core/markov_game.hpp"

namespace lamas {
namespace proto {
class MarkovGameDef;
}

// "gridN" for two agents, "gridNxA" for A agents. Throws UsageError for a size
// below 3 or an agent count outside 2..3.
std::string CornerGridName(int size, int agents);
std::string CornerGridLayout(int size, int agents);
GamePtr MakeCornerGrid(int size, int agents);

struct RandomGameSpec {
  int states = 50;
  int agents = 2;
  int actions = 3;   // per agent, in every state
  int outcomes = 2;  // distinct next states per joint action
  std::uint64_t seed = 1;
};

// "random50" (the seed is in the game's hash, not its name). Throws UsageError
// for counts out of range.
std::string RandomGameName(const RandomGameSpec& spec);
proto::MarkovGameDef RandomGameDefinition(const RandomGameSpec& spec);
GamePtr MakeRandomGame(const RandomGameSpec& spec);

}  // namespace lamas
