#include "common/games/matrix_games.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/error.hpp"
#include "tests/games/conformance.hpp"

namespace lamas {
namespace {

// payoff(game, row, column) = the two rewards of the (only) outcome of that joint action.
std::array<double, 2> Payoff(const MarkovGame& game, int row, int column) {
  std::vector<Outcome> out;
  const int joint[] = {row, column};
  game.outcomes(0, joint, out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].probability, 1.0);
  EXPECT_EQ(out[0].next, 0) << "play returns to the stage";
  EXPECT_EQ(out[0].goal_mask, 0u);
  return {out[0].reward[0], out[0].reward[1]};
}

using Table = std::vector<std::vector<std::array<double, 2>>>;

void ExpectPayoffs(const std::string& name, const Table& expected) {
  const GamePtr game = MakeMatrixGame(MatrixGameSpecByName(name));
  ASSERT_EQ(game->num_actions(0, 0), static_cast<int>(expected.size()));
  ASSERT_EQ(game->num_actions(0, 1), static_cast<int>(expected[0].size()));
  for (std::size_t r = 0; r < expected.size(); ++r) {
    for (std::size_t c = 0; c < expected[r].size(); ++c) {
      EXPECT_EQ(Payoff(*game, r, c), expected[r][c]) << name << " row " << r << " column " << c;
    }
  }
}

TEST(MatrixGames, PrisonersDilemmaPaysTheTextbookPayoffs) {
  ExpectPayoffs("pd", {{{3, 3}, {0, 5}}, {{5, 0}, {1, 1}}});
  const GamePtr pd = MakeMatrixGame(MatrixGameSpecByName("pd"));
  EXPECT_EQ(pd->action_name(0, 0, 0), "C");
  EXPECT_EQ(pd->action_name(0, 1, 1), "D");
}

TEST(MatrixGames, CoordinationPaysOneOnTheDiagonalOnly) {
  ExpectPayoffs("coordination", {{{1, 1}, {0, 0}}, {{0, 0}, {1, 1}}});
}

TEST(MatrixGames, ClimbingGameHasClausBoutilierIdenticalPayoffs) {
  ExpectPayoffs("climbing", {{{11, 11}, {-30, -30}, {0, 0}},
                             {{-30, -30}, {7, 7}, {6, 6}},
                             {{0, 0}, {0, 0}, {5, 5}}});
}

TEST(MatrixGames, MatchingPenniesIsZeroSum) {
  ExpectPayoffs("pennies", {{{1, -1}, {-1, 1}}, {{-1, 1}, {1, -1}}});
}

TEST(MatrixGames, AreOneStateGamesWithoutTerminalState) {
  for (const std::string& name : MatrixGameNames()) {
    const GamePtr game = MakeMatrixGame(MatrixGameSpecByName(name));
    EXPECT_EQ(game->name(), name);
    EXPECT_EQ(game->num_agents(), 2);
    EXPECT_EQ(game->num_states(), 1);
    EXPECT_EQ(game->start_state(), 0);
    EXPECT_FALSE(game->is_terminal(0));
    EXPECT_EQ(game->state_name(0), "stage");
    EXPECT_EQ(game->random_start_states(), std::vector<StateId>{0});
  }
}

TEST(MatrixGames, RewardBoundsAreEachPlayersPayoffRange) {
  const GamePtr climbing = MakeMatrixGame(MatrixGameSpecByName("climbing"));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(climbing->reward_bounds(i).min, -30);
    EXPECT_EQ(climbing->reward_bounds(i).max, 11);
  }
  const GamePtr pd = MakeMatrixGame(MatrixGameSpecByName("pd"));
  EXPECT_EQ(pd->reward_bounds(1).min, 0);
  EXPECT_EQ(pd->reward_bounds(1).max, 5);
  const GamePtr pennies = MakeMatrixGame(MatrixGameSpecByName("pennies"));
  EXPECT_EQ(pennies->reward_bounds(0).min, -1);
  EXPECT_EQ(pennies->reward_bounds(0).max, 1);
}

TEST(MatrixGames, RenderShowsThePayoffBimatrix) {
  const GamePtr pd = MakeMatrixGame(MatrixGameSpecByName("pd"));
  EXPECT_EQ(pd->render(0),
            "pd (rows: player 1, columns: player 2; payoffs p1, p2)\n"
            "       C      D\n"
            "C   3, 3   0, 5\n"
            "D   5, 0   1, 1");
}

TEST(MatrixGames, UnknownNameListsTheBuiltins) {
  try {
    MatrixGameSpecByName("chicken");
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown matrix game 'chicken': expected one of pd, coordination, climbing, "
                 "pennies");
  }
}

TEST(MatrixGames, MalformedSpecsAreUsageErrors) {
  MatrixGameSpec spec = MatrixGameSpecByName("pd");
  spec.payoff[1].pop_back();
  EXPECT_THROW(MakeMatrixGame(spec), UsageError);
  spec = MatrixGameSpecByName("pd");
  spec.payoff[0] = {2, 2, 2, 2};  // no reward range to normalise with
  EXPECT_THROW(MakeMatrixGame(spec), UsageError);
  spec = MatrixGameSpecByName("pd");
  spec.payoff[0][3] = std::nan("");
  EXPECT_THROW(MakeMatrixGame(spec), UsageError);
  spec = MatrixGameSpecByName("pd");
  spec.column_actions.clear();
  EXPECT_THROW(MakeMatrixGame(spec), UsageError);
}

TEST(MatrixGames, ConformToTheMarkovGameContract) {
  for (const std::string& name : MatrixGameNames()) {
    SCOPED_TRACE(name);
    ExpectConformingGame(*MakeMatrixGame(MatrixGameSpecByName(name)), /*episodes=*/20,
                         /*seed=*/7);
  }
}

}  // namespace
}  // namespace lamas
