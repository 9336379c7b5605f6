// The scaling study's games (scaling_games.hpp): corner grids follow the GG1
// layout rules, and random games are pure functions of their seed that survive
// the game-file format.
#include "common/games/scaling_games.hpp"

#include <gtest/gtest.h>

#include <set>

#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"
#include "common/games/grid_games.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {
namespace {

TEST(CornerGrid, SizeThreeWithTwoAgentsHasGG1sStartsGoalsAndStates) {
  const GridSpec corner = ParseGridLayout(CornerGridLayout(3, 2));
  const GridSpec gg1 = ParseGridLayout(kGG1Layout);
  EXPECT_EQ(corner.starts, gg1.starts);
  EXPECT_EQ(corner.goals, gg1.goals);
  EXPECT_EQ(MakeCornerGrid(3, 2)->num_states(), MakeGG1()->num_states());
}

TEST(CornerGrid, GoalsAreInTheCornersOppositeTheStarts) {
  const auto grid = std::dynamic_pointer_cast<const GridGame>(MakeCornerGrid(5, 3));
  ASSERT_NE(grid, nullptr);
  const GridSpec& spec = grid->spec();
  EXPECT_EQ(grid->name(), "grid5x3");
  EXPECT_EQ(spec.starts, (std::vector<int>{spec.cell(0, 0), spec.cell(4, 0), spec.cell(1, 0)}));
  EXPECT_EQ(spec.goals, (std::vector<int>{spec.cell(4, 4), spec.cell(0, 4), spec.cell(3, 4)}));
}

TEST(CornerGrid, RefusesSizesAndAgentCountsOutOfRange) {
  EXPECT_THROW(MakeCornerGrid(2, 2), UsageError);
  EXPECT_THROW(MakeCornerGrid(4, 4), UsageError);
}

TEST(RandomGame, IsAPureFunctionOfItsSeed) {
  RandomGameSpec spec;
  spec.seed = 7;
  const std::string first = GameHash(*MakeRandomGame(spec));
  EXPECT_EQ(GameHash(*MakeRandomGame(spec)), first);
  spec.seed = 8;
  EXPECT_NE(GameHash(*MakeRandomGame(spec)), first);
}

TEST(RandomGame, HasTheRequestedSizeAndStochasticTransitions) {
  const RandomGameSpec spec;  // 50 states, 2 agents, 3 actions, 2 outcomes
  const proto::MarkovGameDef def = RandomGameDefinition(spec);
  ASSERT_EQ(def.states_size(), 50);
  for (const proto::State& state : def.states()) {
    ASSERT_EQ(state.transitions_size(), 9);
    for (const proto::JointTransition& t : state.transitions()) {
      ASSERT_EQ(t.outcomes_size(), 2);
      EXPECT_NE(t.outcomes(0).next_state(), t.outcomes(1).next_state());
      // Weights in [1, 3): each probability lies in (1/4, 3/4).
      EXPECT_GT(t.outcomes(0).probability(), 0.25);
      EXPECT_LT(t.outcomes(0).probability(), 0.75);
    }
  }
  // General sum: the agents' rewards differ somewhere.
  std::set<double> differences;
  for (const proto::State& state : def.states()) {
    for (const proto::JointTransition& t : state.transitions()) {
      differences.insert(t.outcomes(0).reward(0) - t.outcomes(0).reward(1));
    }
  }
  EXPECT_GT(differences.size(), 100u);
}

TEST(RandomGame, SurvivesTheGameFileFormat) {
  const GamePtr game = MakeRandomGame(RandomGameSpec{});
  EXPECT_EQ(GameHash(*GameFromText(ToText(*game), "random50.textproto")), GameHash(*game));
}

}  // namespace
}  // namespace lamas
