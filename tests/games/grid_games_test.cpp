// The built-in Hu & Wellman grid games against the paper (JMLR 2003, §5.1): state
// and tuple counts, the worked transition examples, and the terminal rules.
#include "common/games/grid_games.hpp"

#include <gtest/gtest.h>

#include "common/games/grid_game.hpp"
#include "tests/games/conformance.hpp"
#include "tests/games/grid_scenario.hpp"

namespace lamas {
namespace {

using enum Move;

// Next state name, probability and rewards of each outcome, for exact comparison.
struct Expected {
  const char* next;
  double probability;
  double reward1;
  double reward2;
  bool collision = false;
};

void ExpectOutcomes(const GridGame& game, const std::vector<Outcome>& got,
                    const std::vector<Expected>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    SCOPED_TRACE("outcome " + std::to_string(k));
    EXPECT_EQ(game.state_name(got[k].next), want[k].next);
    EXPECT_EQ(got[k].probability, want[k].probability);
    EXPECT_EQ(got[k].reward[0], want[k].reward1);
    EXPECT_EQ(got[k].reward[1], want[k].reward2);
    EXPECT_EQ(got[k].collision, want[k].collision);
  }
}

TEST(GridGames, GG1Has57NonTerminalStatesAnd424StateActionTuples) {
  const GamePtr game = MakeGG1();
  EXPECT_EQ(NonTerminalStates(*game).size(), 57u);
  EXPECT_EQ(CountStateActionTuples(*game), 424);
}

TEST(GridGames, GG2Has56NonTerminalStatesAnd382StateActionTuples) {
  for (bool two_way : {false, true}) {
    const GamePtr game = MakeGG2(two_way);
    EXPECT_EQ(NonTerminalStates(*game).size(), 56u) << game->name();
    EXPECT_EQ(CountStateActionTuples(*game), 382) << game->name();
  }
}

TEST(GridGames, BuiltInsAreNamedGg1Gg2AndGg2Twoway) {
  EXPECT_EQ(MakeGG1()->name(), "gg1");
  EXPECT_EQ(MakeGG2()->name(), "gg2");
  EXPECT_EQ(MakeGG2(/*two_way=*/true)->name(), "gg2-twoway");
}

TEST(GridGames, BothGamesStartAtZeroTwoInTheLowerCorners) {
  const GamePtr gg1 = MakeGG1();
  const GamePtr gg2 = MakeGG2();
  EXPECT_EQ(gg1->state_name(gg1->start_state()), "(0 2)");
  EXPECT_EQ(gg2->state_name(gg2->start_state()), "(0 2)");
  EXPECT_EQ(gg1->render(gg1->start_state()),
            "b . a\n"
            ". . .\n"
            "1 . 2\n");
  EXPECT_EQ(gg2->render(gg2->start_state()),
            ". + .\n"
            ". . .\n"
            "1 . 2\n");
}

TEST(GridGames, RewardsAreBoundedByCollisionAndGoalReward) {
  const RewardBounds bounds = MakeGG1()->reward_bounds(1);
  EXPECT_EQ(bounds.min, -1.0);
  EXPECT_EQ(bounds.max, 100.0);
}

TEST(GridGames, GG1IsDeterministic) {
  const GamePtr game = MakeGG1();
  std::vector<Outcome> out;
  for (StateId s : NonTerminalStates(*game)) {
    ForEachJointAction(*game, s, [&](std::span<const int> joint) {
      game->outcomes(s, joint, out);
      EXPECT_EQ(out.size(), 1u) << game->state_name(s);
    });
  }
}

// Table 4: Q(Right, Left) = -1 + 0.99 * 97 because both bounce out of cell 1.
TEST(GridGames, GG1RightLeftFromStartCollidesInCellOne) {
  const auto game = AsGrid(MakeGG1());
  ExpectOutcomes(*game, Play(*game, game->start_state(), {kRight, kLeft}),
                 {{"(0 2)", 1.0, -1.0, -1.0, true}});
}

TEST(GridGames, GG1UpUpFromStartMovesBothAgentsUp) {
  const auto game = AsGrid(MakeGG1());
  ExpectOutcomes(*game, Play(*game, game->start_state(), {kUp, kUp}), {{"(3 5)", 1.0, 0.0, 0.0}});
}

TEST(GridGames, GG1EpisodeEndsWhenOneAgentReachesItsGoal) {
  const auto game = AsGrid(MakeGG1());
  const auto out = Play(*game, At(*game, {5, 3}), {kUp, kRight});
  ExpectOutcomes(*game, out, {{"(8 4)", 1.0, 100.0, 0.0}});
  EXPECT_TRUE(game->is_terminal(out[0].next));
  EXPECT_EQ(out[0].goal_mask, 1u);
}

TEST(GridGames, GG1BothReachingTheirGoalsAtOnceAreBothRewarded) {
  const auto game = AsGrid(MakeGG1());
  const auto out = Play(*game, At(*game, {5, 3}), {kUp, kUp});
  ExpectOutcomes(*game, out, {{"(8 6)", 1.0, 100.0, 100.0}});
  EXPECT_EQ(out[0].goal_mask, 3u);
}

TEST(GridGames, GG1AgentOneStandingOnAgentTwosGoalIsNotTerminal) {
  const auto game = AsGrid(MakeGG1());
  const auto out = Play(*game, At(*game, {3, 2}), {kUp, kUp});
  ExpectOutcomes(*game, out, {{"(6 5)", 1.0, 0.0, 0.0}});
  EXPECT_FALSE(game->is_terminal(out[0].next));
  EXPECT_EQ(out[0].goal_mask, 0u);
}

// Cell 8 is agent 1's goal, so entering it together is no collision.
TEST(GridGames, GG1BothMayEnterAgentOnesGoalTogether) {
  const auto game = AsGrid(MakeGG1());
  const auto out = Play(*game, At(*game, {5, 7}), {kUp, kRight});
  ExpectOutcomes(*game, out, {{"(8 8)", 1.0, 100.0, 0.0}});
  EXPECT_TRUE(game->is_terminal(out[0].next));
  EXPECT_EQ(game->render(out[0].next),
            "b . *\n"
            ". . .\n"
            ". . .\n");
}

TEST(GridGames, GG2UpLeftFromStartMatchesHuWellman) {
  const auto game = AsGrid(MakeGG2());
  ExpectOutcomes(*game, Play(*game, game->start_state(), {kUp, kLeft}),
                 {{"(0 1)", 0.5, 0.0, 0.0}, {"(3 1)", 0.5, 0.0, 0.0}});
}

TEST(GridGames, GG2RightUpFromStartMatchesHuWellman) {
  const auto game = AsGrid(MakeGG2());
  ExpectOutcomes(*game, Play(*game, game->start_state(), {kRight, kUp}),
                 {{"(1 2)", 0.5, 0.0, 0.0}, {"(1 5)", 0.5, 0.0, 0.0}});
}

TEST(GridGames, GG2UpUpFromStartGivesFourOutcomesOfAQuarter) {
  const auto game = AsGrid(MakeGG2());
  ExpectOutcomes(*game, Play(*game, game->start_state(), {kUp, kUp}),
                 {{"(0 2)", 0.25, 0.0, 0.0},
                  {"(0 5)", 0.25, 0.0, 0.0},
                  {"(3 2)", 0.25, 0.0, 0.0},
                  {"(3 5)", 0.25, 0.0, 0.0}});
}

TEST(GridGames, GG2BothEnteringTheSharedGoalEndTheEpisodeTogether) {
  const auto game = AsGrid(MakeGG2());
  const auto out = Play(*game, At(*game, {6, 8}), {kRight, kLeft});
  ExpectOutcomes(*game, out, {{"(7 7)", 1.0, 100.0, 100.0}});
  EXPECT_TRUE(game->is_terminal(out[0].next));
  EXPECT_EQ(out[0].goal_mask, 3u);
}

// A failed Up leaves agent 1 on cell 0, which agent 2 is entering: a collision.
TEST(GridGames, GG2FailedUpIntoAnArrivingAgentIsACollision) {
  const auto game = AsGrid(MakeGG2());
  ExpectOutcomes(*game, Play(*game, At(*game, {0, 3}), {kUp, kDown}),
                 {{"(0 3)", 0.5, -1.0, -1.0, true}, {"(3 0)", 0.5, 0.0, 0.0}});
}

TEST(GridGames, GG2DownIntoTheLowerCornersIsCertain) {
  const auto game = AsGrid(MakeGG2());
  ExpectOutcomes(*game, Play(*game, At(*game, {3, 5}), {kDown, kDown}), {{"(0 2)", 1.0, 0.0, 0.0}});
}

TEST(GridGames, TwoWayGG2DownIntoTheLowerCornersSucceedsWithHalf) {
  const auto game = AsGrid(MakeGG2(/*two_way=*/true));
  ExpectOutcomes(*game, Play(*game, At(*game, {3, 5}), {kDown, kDown}),
                 {{"(0 2)", 0.25, 0.0, 0.0},
                  {"(0 5)", 0.25, 0.0, 0.0},
                  {"(3 2)", 0.25, 0.0, 0.0},
                  {"(3 5)", 0.25, 0.0, 0.0}});
}

// Two of the four barrier draws collide and bounce to (0 3); the third fails both
// moves, reaching (0 3) without a collision, so it stays a separate outcome.
TEST(GridGames, TwoWayGG2MergesEqualOutcomesButKeepsDifferentRewardsApart) {
  const auto game = AsGrid(MakeGG2(/*two_way=*/true));
  ExpectOutcomes(*game, Play(*game, At(*game, {0, 3}), {kUp, kDown}),
                 {{"(0 3)", 0.25, 0.0, 0.0},
                  {"(0 3)", 0.5, -1.0, -1.0, true},
                  {"(3 0)", 0.25, 0.0, 0.0}});
}

TEST(GridGames, LayoutsRoundTripThroughFormat) {
  for (const char* layout : {kGG1Layout, kGG2Layout}) {
    const GridSpec spec = ParseGridLayout(layout);
    const std::string text = FormatGridLayout(spec);
    EXPECT_EQ(FormatGridLayout(ParseGridLayout(text)), text);
    const GridSpec back = ParseGridLayout(text);
    EXPECT_EQ(back.starts, spec.starts);
    EXPECT_EQ(back.goals, spec.goals);
    EXPECT_EQ(back.barriers, spec.barriers);
    EXPECT_EQ(back.name, spec.name);
  }
}

TEST(GridGames, GG2LayoutHasBarriersOnCellsZeroAndTwoAndOneSharedGoal) {
  const GridSpec spec = ParseGridLayout(kGG2Layout);
  EXPECT_EQ(spec.starts, (std::vector<int>{0, 2}));
  EXPECT_EQ(spec.goals, (std::vector<int>{7, 7}));
  EXPECT_EQ(spec.barriers,
            (std::vector<bool>{true, false, true, false, false, false, false, false, false}));
  EXPECT_EQ(FormatGridLayout(spec),
            "name: gg2\n"
            ".   ab  .\n"
            ".   .   .\n"
            "A^  .   B^\n");
}

TEST(GridGames, GG1Conforms) { ExpectConformingGame(*MakeGG1(), /*episodes=*/200, /*seed=*/1); }
TEST(GridGames, GG2Conforms) { ExpectConformingGame(*MakeGG2(), /*episodes=*/200, /*seed=*/2); }
TEST(GridGames, TwoWayGG2Conforms) {
  ExpectConformingGame(*MakeGG2(/*two_way=*/true), /*episodes=*/200, /*seed=*/3);
}

}  // namespace
}  // namespace lamas
