// The parameterised GridGame: layout parsing and its errors, the move, collision
// and barrier rules as ASCII scenarios (3 and 4 agents included), the state space
// against brute-force counts, and conformance of larger grids.
#include "common/games/grid_game.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "common/core/error.hpp"
#include "tests/games/conformance.hpp"
#include "tests/games/grid_scenario.hpp"

namespace lamas {
namespace {

using enum Move;

// The rewards of the first n agents in outcome o.
std::vector<double> Rewards(const Outcome& o, int n) {
  return std::vector<double>(o.reward.begin(), o.reward.begin() + n);
}

// A 5x5 three-agent grid with walls and a barrier (used for counts and conformance).
constexpr char kFiveByFive[] =
    "name: five\n"
    "a   .   .   .   b\n"
    ".   #   .   #   .\n"
    ".   .   c   .   .\n"
    ".   #   .   #   .\n"
    "A^  .   C   .   B\n";

// ---- Parsing -----------------------------------------------------------------

TEST(GridLayout, ParsesHeaderValuesAndNumbersCellsFromTheBottomLeft) {
  const GridSpec spec = ParseGridLayout(
      "// a comment\n"
      "name: tiny\n"
      "goal_reward: 10\n"
      "collision_reward: -2.5\n"
      "step_reward: -0.1\n"
      "barrier_probability: 0.25\n"
      "two_way_barrier: true\n"
      "\n"
      "b   #   a\n"
      "A^  .   B\n");
  EXPECT_EQ(spec.name, "tiny");
  EXPECT_EQ(spec.width, 3);
  EXPECT_EQ(spec.height, 2);
  EXPECT_EQ(spec.num_agents, 2);
  EXPECT_EQ(spec.starts, (std::vector<int>{0, 2}));
  EXPECT_EQ(spec.goals, (std::vector<int>{5, 3}));
  EXPECT_EQ(spec.walls, (std::vector<bool>{false, false, false, false, true, false}));
  EXPECT_EQ(spec.barriers, (std::vector<bool>{true, false, false, false, false, false}));
  EXPECT_EQ(spec.goal_reward, 10.0);
  EXPECT_EQ(spec.collision_reward, -2.5);
  EXPECT_EQ(spec.step_reward, -0.1);
  EXPECT_EQ(spec.barrier_probability, 0.25);
  EXPECT_TRUE(spec.two_way_barrier);
}

TEST(GridLayout, FormatRoundTripsEveryField) {
  const GridSpec spec = ParseGridLayout(
      "name: full\ngoal_reward: 7.125\ncollision_reward: -3\nstep_reward: 0.1\n"
      "barrier_probability: 0.3\ntwo_way_barrier: true\n"
      "a   bc   #   .\n"
      "A^  B    .   C^\n");
  const GridSpec back = ParseGridLayout(FormatGridLayout(spec));
  EXPECT_EQ(back.name, spec.name);
  EXPECT_EQ(back.width, spec.width);
  EXPECT_EQ(back.height, spec.height);
  EXPECT_EQ(back.starts, spec.starts);
  EXPECT_EQ(back.goals, spec.goals);
  EXPECT_EQ(back.walls, spec.walls);
  EXPECT_EQ(back.barriers, spec.barriers);
  EXPECT_EQ(back.goal_reward, spec.goal_reward);
  EXPECT_EQ(back.collision_reward, spec.collision_reward);
  EXPECT_EQ(back.step_reward, spec.step_reward);
  EXPECT_EQ(back.barrier_probability, spec.barrier_probability);
  EXPECT_EQ(back.two_way_barrier, spec.two_way_barrier);
}

struct BadLayout {
  const char* problem;
  const char* text;
  const char* where;  // the line the message must name
  const char* what;   // a phrase of the message
};

TEST(GridLayout, EveryBadLayoutGivesAOneLineUsageErrorNamingTheLine) {
  const BadLayout cases[] = {
      {"ragged rows", "b . a\n. .\nA . B\n", "line 2:", "row has 2 cells, expected 3"},
      {"unknown token", "b . a\n. x .\nA . B\n", "line 2:", "unknown mark 'x'"},
      {"'.' with marks", "b . a\n. .A .\n. . B\n", "line 2:", "'.' must stand alone"},
      {"repeated mark", "b . a\n. . .\nA^^ . B\n", "line 3:", "repeated '^'"},
      {"missing start", "b . a\n. . .\nA . .\n", "lines 1-3:", "agent 2 has no start ('B')"},
      {"missing goal", "b . .\n. . .\nA . B\n", "lines 1-3:", "agent 1 has no goal ('a')"},
      {"duplicate start", "b . a\nA . .\nA . B\n", "line 3:", "second start for agent 1"},
      {"duplicate goal", "b . a\n. a .\nA . B\n", "line 2:", "second goal for agent 1"},
      {"one agent", "name: solo\na . .\nA . .\n", "lines 2-3:", "1 agent; a grid game needs 2 to 4"},
      {"start on a wall", "b . a\n. . .\nA# . B\n", "line 3:", "agent 1 starts on a wall"},
      {"goal on a wall", "b# . a\n. . .\nA . B\n", "line 1:", "agent 2's goal is on a wall"},
      {"start on own goal", "b . .\n. . .\nAa . B\n", "line 3:", "agent 1 starts on its own goal"},
      {"shared start", "b . a\n. . .\nAB . .\n", "line 3:", "start on the same cell"},
      {"barrier on a wall", "b . a\n. #^ .\nA . B\n", "line 2:", "a barrier on a wall"},
      {"isolated cell", "b . a .\n# # # #\nA . B #\n# # # .\n", "line 4:", "no legal move"},
      {"bad number", "goal_reward: lots\nb . a\nA . B\n", "line 1:", "goal_reward must be a finite"},
      {"trailing junk", "step_reward: 1x\nb . a\nA . B\n", "line 1:", "step_reward must be a finite"},
      {"bad bool", "two_way_barrier: yes\nb . a\nA . B\n", "line 1:", "true or false"},
      {"barrier_probability 0", "// p\nbarrier_probability: 0\nb . a\nA . B\n", "line 2:",
       "barrier_probability must be in (0, 1], got 0"},
      {"barrier_probability 1.5", "barrier_probability: 1.5\nb . a\nA . B\n", "line 1:",
       "barrier_probability must be in (0, 1], got 1.5"},
      {"unknown key", "speed: 3\nb . a\nA . B\n", "line 1:", "unknown key 'speed'"},
      {"duplicate key", "name: x\nname: y\nb . a\nA . B\n", "line 2:", "duplicate key 'name'"},
      {"header after rows", "b . a\nA . B\nname: late\n", "line 3:", "header line after the grid"},
      {"name with a space", "name: my game\nb . a\nA . B\n", "line 1:", "name must be"},
      {"equal rewards", "goal_reward: 0\ncollision_reward: 0\nb . a\nA . B\n", "line 1:",
       "all equal"},
      {"no rows", "name: empty\n", "lines 1-1:", "no grid rows"},
  };
  for (const BadLayout& c : cases) {
    SCOPED_TRACE(c.problem);
    try {
      ParseGridLayout(c.text);
      ADD_FAILURE() << "no error";
    } catch (const UsageError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(std::string("grid layout ") + c.where), std::string::npos) << message;
      EXPECT_NE(message.find(c.what), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST(GridGame, ConstructorRejectsAnInconsistentSpec) {
  GridSpec spec = ParseGridLayout("b . a\nA . B\n");
  spec.starts[1] = 6;
  EXPECT_THROW(GridGame{spec}, UsageError);
  spec = ParseGridLayout("b . a\nA . B\n");
  spec.num_agents = 5;
  EXPECT_THROW(GridGame{spec}, UsageError);
}

// ---- Moves and rules -----------------------------------------------------------

TEST(GridGame, OnlyInBoundsMovesAreLegalAtCornersEdgesAndCentre) {
  // Cells 9 10 11 / 6 7 8 / 3 4 5 / 0 1 2; agent 2 waits on cell 2.
  const auto game = Grid("a b .\n. . .\n. . .\nA . B\n");
  const auto moves = [&](int c1) { return game->legal_moves(At(*game, {c1, 2}), 0); };
  EXPECT_EQ(moves(0), (std::vector<Move>{kRight, kUp}));
  EXPECT_EQ(moves(1), (std::vector<Move>{kLeft, kRight, kUp}));
  EXPECT_EQ(moves(3), (std::vector<Move>{kRight, kDown, kUp}));
  EXPECT_EQ(moves(4), (std::vector<Move>{kLeft, kRight, kDown, kUp}));
  EXPECT_EQ(moves(11), (std::vector<Move>{kLeft, kDown}));
  EXPECT_EQ(game->action_name(At(*game, {1, 2}), 0, 2), "Up");
  EXPECT_EQ(game->num_actions(At(*game, {1, 2}), 0), 3);
}

TEST(GridGame, WallsRemoveMovesAndNeverHoldAnAgent) {
  // Cells 3 4 5 / 0 1 2 with a wall on cell 4: Up from cell 1 is not a move.
  const auto game = Grid("b # a\nA . B\n");
  const StateId s = game->start_state();
  EXPECT_EQ(game->legal_moves(s, 0), (std::vector<Move>{kRight, kUp}));
  EXPECT_EQ(game->legal_moves(At(*game, {1, 2}), 0), (std::vector<Move>{kLeft, kRight}));
  EXPECT_EQ(game->state_of(std::vector<int>{4, 2}), kNoState);
  EXPECT_EQ(game->render(s), "b # a\n1 . 2\n");
}

TEST(GridGame, BothAgentsBounceBackWhenEnteringTheSameCell) {
  const auto game = Grid("b . a\nA . B\n");
  const auto out = Play(*game, game->start_state(), {kRight, kLeft});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(game->render(out[0].next), "b . a\n1 . 2\n");
  EXPECT_EQ(Rewards(out[0], 2), (std::vector<double>{-1, -1}));
  EXPECT_TRUE(out[0].collision);
}

TEST(GridGame, SwappingCellsIsAllowedWithoutPenalty) {
  const auto game = Grid("b . a\nA B .\n");
  const auto out = Play(*game, game->start_state(), {kRight, kLeft});
  EXPECT_EQ(game->render(out[0].next), "b . a\n2 1 .\n");
  EXPECT_EQ(Rewards(out[0], 2), (std::vector<double>{0, 0}));
  EXPECT_FALSE(out[0].collision);
}

TEST(GridGame, AnAgentMayFollowIntoACellBeingVacated) {
  const auto game = Grid("b . a\nA B .\n");
  const auto out = Play(*game, game->start_state(), {kRight, kRight});
  EXPECT_EQ(game->render(out[0].next), "b . a\n. 1 2\n");
  EXPECT_FALSE(out[0].collision);
}

TEST(GridGame, StepRewardIsPaidForAnOrdinaryMove) {
  const auto game = Grid("step_reward: -0.5\nb . a\nA . B\n");
  const auto out = Play(*game, game->start_state(), {kUp, kUp});
  EXPECT_EQ(Rewards(out[0], 2), (std::vector<double>{-0.5, -0.5}));
  EXPECT_EQ(game->reward_bounds(0).min, -1.0);
  EXPECT_EQ(game->reward_bounds(0).max, 100.0);
}

// Agents 2 and 3 collide on the empty cell; agent 1 was entering agent 2's cell,
// which agent 2 now keeps, so agent 1 bounces too.
TEST(GridGame, AnAgentEnteringTheCellOfABouncedAgentAlsoBounces) {
  const auto game = Grid("a b c .\nA B . C\n");
  const auto out = Play(*game, game->start_state(), {kRight, kRight, kLeft});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(game->render(out[0].next), "a b c .\n1 2 . 3\n");
  EXPECT_EQ(Rewards(out[0], 3), (std::vector<double>{-1, -1, -1}));
}

TEST(GridGame, ThreeAgentsEnteringOneCellAllBounce) {
  const auto game = Grid("a . b\nA . C\n. B c\n");
  const auto out = Play(*game, game->start_state(), {kRight, kUp, kLeft});
  EXPECT_EQ(game->render(out[0].next), "a . b\n1 . 3\n. 2 c\n");
  EXPECT_EQ(Rewards(out[0], 3), (std::vector<double>{-1, -1, -1}));
}

TEST(GridGame, AgentsEnteringTheGoalOfOneOfThemDoNotCollide) {
  const auto game = Grid("a . b\nA c C\n. B .\n");
  const auto out = Play(*game, game->start_state(), {kRight, kUp, kLeft});
  EXPECT_EQ(game->render(out[0].next), "a . b\n. * .\n. . .\n");
  EXPECT_EQ(Rewards(out[0], 3), (std::vector<double>{0, 0, 100}));
  EXPECT_EQ(out[0].goal_mask, 4u);
  EXPECT_TRUE(game->is_terminal(out[0].next));
}

TEST(GridGame, FourAgentsMayRotateAroundASquare) {
  const auto game = Grid("a b c d\nD C . .\nA B . .\n");
  //   D C        A moves Up, D Right, C Down, B Left: a clockwise turn.
  //   A B
  const auto out = Play(*game, game->start_state(), {kUp, kLeft, kDown, kRight});
  EXPECT_EQ(game->render(out[0].next), "a b c d\n1 4 . .\n2 3 . .\n");
  EXPECT_FALSE(out[0].collision);
}

// ---- Barriers ----------------------------------------------------------------

TEST(GridGame, BarrierProbabilityFromTheLayoutIsUsed) {
  const auto game = Grid("barrier_probability: 0.25\nb . a\nA^ . B\n");
  const auto out = Play(*game, game->start_state(), {kUp, kUp});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(game->state_name(out[0].next), "(0 5)");
  EXPECT_EQ(out[0].probability, 0.75);
  EXPECT_EQ(game->state_name(out[1].next), "(3 5)");
  EXPECT_EQ(out[1].probability, 0.25);
}

TEST(GridGame, BarrierProbabilityOneMakesTheMoveCertain) {
  const auto game = Grid("barrier_probability: 1\nb . a\nA^ . B\n");
  EXPECT_EQ(Play(*game, game->start_state(), {kUp, kUp}).size(), 1u);
}

TEST(GridGame, ThreeBarrierMovesGiveEightOrderedOutcomes) {
  const auto game = Grid("a . b . c\nA^ . B^ . C^\n");
  const auto out = Play(*game, game->start_state(), {kUp, kUp, kUp});
  ASSERT_EQ(out.size(), 8u);
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k].probability, 0.125);
    if (k > 0) {
      EXPECT_LT(out[k - 1].next, out[k].next);
    }
  }
  EXPECT_EQ(game->state_name(out[0].next), "(0 2 4)");
  EXPECT_EQ(game->state_name(out[7].next), "(5 7 9)");
}

TEST(GridGame, SampleReturnsTheOutcomeTheUniformFallsIn) {
  const auto game = Grid("barrier_probability: 0.25\nb . a\nA^ . B\n");
  const auto joint = Joint(*game, game->start_state(), {kUp, kUp});
  EXPECT_EQ(game->state_name(game->sample(game->start_state(), joint, 0.7499).next), "(0 5)");
  EXPECT_EQ(game->state_name(game->sample(game->start_state(), joint, 0.75).next), "(3 5)");
}

// ---- State space -------------------------------------------------------------

TEST(GridGame, TerminalStatesHaveNoMoves) {
  const auto game = Grid("b . a\nA . B\n");
  const StateId s = At(*game, {5, 0});
  EXPECT_TRUE(game->is_terminal(s));
  EXPECT_EQ(game->num_actions(s, 0), 0);
  EXPECT_TRUE(game->legal_moves(s, 1).empty());
}

TEST(GridGame, PositionsAndStateOfAreInverse) {
  const auto game = Grid(kFiveByFive);
  for (StateId s = 0; s < game->num_states(); ++s) ASSERT_EQ(game->state_of(game->positions(s)), s);
  EXPECT_EQ(game->state_of(std::vector<int>{1, 1, 3}), kNoState);  // two agents, one plain cell
  EXPECT_EQ(game->state_of(std::vector<int>{0, 1, 99}), kNoState);
}

// The independent count: every open joint position whose shared cells are a goal
// of an agent on them; non-terminal ones have every agent off its own goal.
void ExpectBruteForceCounts(const GridGame& game) {
  const GridSpec& spec = game.spec();
  const int cells = spec.width * spec.height, n = spec.num_agents;
  std::int64_t states = 0, non_terminal = 0;
  std::vector<int> c(n, 0);
  for (std::int64_t code = 0;; ++code) {
    bool ok = true, done = false;
    for (int i = 0; i < n; ++i) {
      ok = ok && !spec.walls[c[i]];
      done = done || c[i] == spec.goals[i];
      bool shared = false, goal = false;
      for (int j = 0; j < n; ++j) {
        if (c[j] == c[i] && j != i) shared = true;
        if (c[j] == c[i] && spec.goals[j] == c[i]) goal = true;
      }
      ok = ok && (!shared || goal);
    }
    states += ok;
    non_terminal += ok && !done;
    int i = n - 1;
    while (i >= 0 && ++c[i] == cells) c[i--] = 0;
    if (i < 0) break;
  }
  EXPECT_EQ(game.num_states(), states);
  EXPECT_EQ(std::int64_t(NonTerminalStates(game).size()), non_terminal);
}

TEST(GridGame, FiveByFiveThreeAgentStatesMatchABruteForceCount) {
  ExpectBruteForceCounts(*Grid(kFiveByFive));
}

TEST(GridGame, EightByEightThreeAgentStatesMatchABruteForceCount) {
  const auto game = Grid(
      "a . . . . . . b\n"
      ". . . . . . . .\n"
      ". . . . . . . .\n"
      ". . . . c . . .\n"
      ". . . . . . . .\n"
      ". . . . . . . .\n"
      ". . . . . . . .\n"
      "A . . . C . . B\n");
  ExpectBruteForceCounts(*game);
  EXPECT_GT(CountStateActionTuples(*game), 0);
}

// 70 x 70 = 4900 cells gives 4900^2 > 2^24 codes, so the index is a hash map.
TEST(GridGame, LargeWalledGridUsesTheSparseIndexWithGG1Counts) {
  GridSpec spec;
  spec.width = spec.height = 70;
  spec.num_agents = 2;
  spec.walls.assign(4900, true);
  spec.barriers.assign(4900, false);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) spec.walls[spec.cell(x, y)] = false;
  }
  spec.starts = {spec.cell(0, 0), spec.cell(2, 0)};
  spec.goals = {spec.cell(2, 2), spec.cell(0, 2)};
  const GridGame game(spec);
  EXPECT_EQ(NonTerminalStates(game).size(), 57u);
  EXPECT_EQ(CountStateActionTuples(game), 424);
  const auto out = Play(game, game.start_state(), {kRight, kLeft});
  EXPECT_EQ(out[0].next, game.start_state());
  EXPECT_TRUE(out[0].collision);
}

// ---- Conformance -------------------------------------------------------------

TEST(GridGame, FiveByFiveThreeAgentGridWithWallsAndBarrierConforms) {
  ExpectConformingGame(*Grid(kFiveByFive), /*episodes=*/300, /*seed=*/11);
}

TEST(GridGame, FourAgentGridWithTwoWayBarriersConforms) {
  const auto game = Grid(
      "two_way_barrier: true\nbarrier_probability: 0.3\n"
      "a   .   .   b\n"
      ".   #   .   .\n"
      ".   cd  .   .\n"
      "A^  B   C^  D\n");
  ExpectConformingGame(*game, /*episodes=*/300, /*seed=*/12);
}

TEST(GridGame, SmallThreeAgentGridConformsExhaustively) {
  const auto game = Grid("a . b\n. c .\nA^ B C^\n");
  ASSERT_LE(CountStateActionTuples(*game), conformance::kExhaustiveTuples);
  ExpectConformingGame(*game, /*episodes=*/100, /*seed=*/13);
}

}  // namespace
}  // namespace lamas
