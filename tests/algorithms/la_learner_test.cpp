#include "common/algorithms/la_learner.hpp"

#include <gtest/gtest.h>

#include "common/automata/entropy.hpp"
#include "common/automata/reinforcement.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/matrix_games.hpp"

namespace lamas {
namespace {

RunConfig Config(const std::string& algorithm) {
  RunConfig config;
  config.algorithm = algorithm;
  config.a = 0.05;
  config.b = 0.0;
  config.K = 1.0;
  config.dummy_states = -1;
  return config;
}

TEST(LaVariant, TheFourAlgorithmsSwitchEntropyAndDummies) {
  EXPECT_FALSE(LaVariantByName("basic")->use_entropy);
  EXPECT_FALSE(LaVariantByName("basic")->use_dummies);
  EXPECT_TRUE(LaVariantByName("stigmergy")->use_dummies);
  EXPECT_FALSE(LaVariantByName("stigmergy")->use_entropy);
  EXPECT_TRUE(LaVariantByName("entropy")->use_entropy);
  EXPECT_FALSE(LaVariantByName("entropy")->use_dummies);
  EXPECT_TRUE(LaVariantByName("proposed")->use_entropy);
  EXPECT_TRUE(LaVariantByName("proposed")->use_dummies);
  EXPECT_FALSE(LaVariantByName("nash-q").has_value());
}

// Recomputes the first step of `proposed` on GG1 by hand from the counter-based
// draws and checks that the learner applied exactly those updates.
TEST(LaLearner, FirstStepOfProposedOnGG1MatchesAHandRecomputation) {
  const GamePtr game = MakeGG1();
  RunConfig config = Config("proposed");
  config.max_steps = 1;
  LaLearner learner(game, config, *LaVariantByName("proposed"), /*seed=*/11, /*run=*/3);
  const ProbabilityTable before = learner.table();
  const std::vector<StateId> dummy_states(learner.dummies().positions().begin(),
                                          learner.dummies().positions().end());
  learner.run_episode(0);

  ProbabilityTable expected = before;
  const CounterRng rng(11, 3);
  const LinearScheme scheme{0.05, 0.0};
  auto replay = [&](int actor, StateId from) {
    std::array<int, kMaxAgents> joint{};
    for (int i = 0; i < 2; ++i) {
      joint[i] = SelectAction(before.probabilities(before.automaton(from, i)),
                              rng.uniform(0, Stream::kActionSelection, actor, i));
    }
    const Outcome o = game->sample(from, std::span<const int>(joint.data(), 2),
                                   rng.uniform(0, Stream::kTransition, actor, -1));
    for (int i = 0; i < 2; ++i) {
      ReinforcementInput in;
      in.reached_own_goal = o.reached_goal(i);
      in.next_terminal = game->is_terminal(o.next);
      in.normalized_reward = NormalizeReward(o.reward[i], game->reward_bounds(i));
      if (!in.next_terminal) {
        const AutomatonId next = before.automaton(o.next, i);
        in.next_entropy = before.entropy(next);
        in.next_num_actions = before.num_actions(next);
      }
      expected.update(before.automaton(from, i), joint[i], Reinforcement(in), scheme);
    }
  };
  replay(0, game->start_state());
  for (int g = 0; g < static_cast<int>(dummy_states.size()); ++g) {
    if (dummy_states[g] != game->start_state()) replay(g + 1, dummy_states[g]);
  }
  EXPECT_EQ(learner.table().sha256(), expected.sha256());
}

TEST(LaLearner, MaximumDummiesUpdateEveryAutomatonButOldStateOncePerStep) {
  const GamePtr game = MakeGG1();
  RunConfig config = Config("proposed");
  config.max_steps = 1;
  LaLearner learner(game, config, *LaVariantByName("proposed"), 1, 0);
  EXPECT_EQ(learner.dummies().num_groups(), 56);  // m - 1 for GG1's 57 states
  const EpisodeMetrics m = learner.run_episode(0);
  // The real agents on (0 2) plus the 55 or 56 dummy groups not on (0 2), two agents each.
  EXPECT_GE(m.la_updates, 2 * 56);
  EXPECT_LE(m.la_updates, 2 * 57);
}

TEST(LaLearner, DummyStatesAreDistinctNonTerminalStates) {
  const GamePtr game = MakeGG1();
  RunConfig config = Config("stigmergy");
  config.dummy_states = 20;
  LaLearner learner(game, config, *LaVariantByName("stigmergy"), 5, 0);
  std::vector<StateId> states(learner.dummies().positions().begin(), learner.dummies().positions().end());
  ASSERT_EQ(states.size(), 20u);
  std::sort(states.begin(), states.end());
  EXPECT_EQ(std::unique(states.begin(), states.end()), states.end());
  for (StateId s : states) EXPECT_FALSE(game->is_terminal(s));
}

TEST(LaLearner, BasicAndEntropyHaveNoDummies) {
  const GamePtr game = MakeGG1();
  for (const char* name : {"basic", "entropy"}) {
    LaLearner learner(game, Config(name), *LaVariantByName(name), 1, 0);
    EXPECT_EQ(learner.dummies().num_groups(), 0) << name;
    RunConfig one = Config(name);
    one.max_steps = 1;
    LaLearner single(game, one, *LaVariantByName(name), 1, 0);
    EXPECT_EQ(single.run_episode(0).la_updates, 2) << name;
  }
}

TEST(LaLearner, SameSeedAndRunGiveTheSameTable) {
  const GamePtr game = MakeGG1();
  LaLearner a(game, Config("proposed"), *LaVariantByName("proposed"), 9, 2);
  LaLearner b(game, Config("proposed"), *LaVariantByName("proposed"), 9, 2);
  LaLearner c(game, Config("proposed"), *LaVariantByName("proposed"), 9, 3);
  for (int e = 0; e < 20; ++e) {
    a.run_episode(e);
    b.run_episode(e);
    c.run_episode(e);
  }
  EXPECT_EQ(a.table().sha256(), b.table().sha256());
  EXPECT_NE(a.table().sha256(), c.table().sha256());
}

TEST(LaLearner, EpisodesEndAtTheGoalOrAtMaxSteps) {
  const GamePtr game = MakeGG1();
  RunConfig config = Config("basic");
  config.max_steps = 7;
  LaLearner learner(game, config, *LaVariantByName("basic"), 3, 0);
  for (int e = 0; e < 50; ++e) {
    const EpisodeMetrics m = learner.run_episode(e);
    EXPECT_LE(m.steps, 7);
    const bool someone_scored = m.reward[0] >= 50 || m.reward[1] >= 50;
    EXPECT_TRUE(m.steps == 7 || someone_scored) << "episode " << e;
  }
}

TEST(LaLearner, KGrowthRaisesKAfterEveryEpisode) {
  const GamePtr game = MakeGG1();
  RunConfig config = Config("proposed");
  config.K_growth = 0.5;
  config.max_steps = 3;
  LaLearner learner(game, config, *LaVariantByName("proposed"), 3, 0);
  for (int e = 0; e < 4; ++e) learner.run_episode(e);
  EXPECT_DOUBLE_EQ(learner.current_K(), 3.0);
}

TEST(LaLearner, WalkingDummiesStayOnDistinctNonTerminalStates) {
  const GamePtr game = MakeGG1();
  RunConfig config = Config("proposed");
  config.dummy_mode = DummyMode::kWalking;
  config.dummy_states = 30;
  LaLearner learner(game, config, *LaVariantByName("proposed"), 4, 0);
  for (int e = 0; e < 30; ++e) {
    learner.run_episode(e);
    for (StateId s : learner.dummies().positions()) ASSERT_FALSE(game->is_terminal(s));
  }
  EXPECT_GT(learner.steps_taken(), 0u);
}

TEST(LaLearner, CumulativeNormalizationRunsAndDiffersFromImmediate) {
  const GamePtr game = MakeGG1();
  RunConfig immediate = Config("proposed");
  RunConfig cumulative = Config("proposed");
  cumulative.normalization = Normalization::kCumulative;
  LaLearner a(game, immediate, *LaVariantByName("proposed"), 2, 0);
  LaLearner b(game, cumulative, *LaVariantByName("proposed"), 2, 0);
  for (int e = 0; e < 10; ++e) {
    a.run_episode(e);
    b.run_episode(e);
  }
  EXPECT_NE(a.table().sha256(), b.table().sha256());
}

// Statistical, fixed seed: L_R-I on the prisoner's dilemma must lock into the
// dominant action (Defect, index 1) for both agents; 2000 plays at a = 0.05 leave a
// probability of defecting above 0.9 in every one of 5 seeds.
TEST(LaLearner, LriLearnsToDefectInThePrisonersDilemma) {
  const GamePtr game = MakeMatrixGame(MatrixGameSpecByName("pd"));
  RunConfig config = Config("basic");
  config.max_steps = 2000;
  for (int seed = 1; seed <= 5; ++seed) {
    LaLearner learner(game, config, *LaVariantByName("basic"), seed, 0);
    learner.run_episode(0);
    const ProbabilityTable& table = learner.table();
    EXPECT_GT(table.probabilities(table.automaton(0, 0))[1], 0.9) << "seed " << seed;
    EXPECT_GT(table.probabilities(table.automaton(0, 1))[1], 0.9) << "seed " << seed;
  }
}

}  // namespace
}  // namespace lamas
