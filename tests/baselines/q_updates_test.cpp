// Exact single-step updates of the Q baselines, checked against hand computations
// on the toy chain game (toy_chain_game.hpp). Steps are fed to the rules directly.
#include <gtest/gtest.h>

#include <array>

#include "common/baselines/nash_bargaining_learner.hpp"
#include "common/baselines/nash_q_learner.hpp"
#include "common/baselines/single_q_learner.hpp"
#include "common/core/error.hpp"
#include "tests/baselines/toy_chain_game.hpp"

namespace lamas {
namespace {

using testing::ToyChainGame;

RunConfig HandConfig(double alpha) {
  RunConfig config;
  config.alpha = alpha;
  config.gamma = 0.9;
  return config;
}

// Feeds one joint step (s, joint) -> next with rewards (r1, r2) to `rule`.
void Feed(AgentRule& rule, StateId s, std::array<int, 2> joint, StateId next, double r1, double r2,
          bool ended) {
  Outcome o;
  o.probability = 1.0;
  o.next = next;
  o.reward[0] = r1;
  o.reward[1] = r2;
  rule.observe(StepView{s, joint, &o, ended, 0});
}

// The two steps every test below feeds: the goal step at s1 (ends the episode),
// then the step s0 -> s1 that bootstraps from s1.
void FeedGoalThenBootstrap(AgentRule& rule) {
  Feed(rule, 1, {1, 1}, 2, 10.0, 20.0, /*ended=*/true);
  Feed(rule, 0, {0, 1}, 1, 1.0, 2.0, /*ended=*/false);
}

TEST(SingleQ, OneUpdateIsTheWatkinsRuleOnTheAgentsOwnAction) {
  const ToyChainGame game;
  const RunConfig config = HandConfig(0.5);
  SingleQAgent first(game, config, 1, 0, /*agent=*/0);
  SingleQAgent second(game, config, 1, 0, /*agent=*/1);
  FeedGoalThenBootstrap(first);
  FeedGoalThenBootstrap(second);
  // Q(s1, 1) = 0.5 * 10 (no future: the episode ended); Q(s0, 0) = 0.5 (1 + 0.9 * 5).
  EXPECT_DOUBLE_EQ(first.q(1, 1), 5.0);
  EXPECT_DOUBLE_EQ(first.q(0, 0), 2.75);
  EXPECT_DOUBLE_EQ(first.q(0, 1), 0.0);
  // Agent 2 learns from its own action (1) and reward: 0.5 * 20, 0.5 (2 + 0.9 * 10).
  EXPECT_DOUBLE_EQ(second.q(1, 1), 10.0);
  EXPECT_DOUBLE_EQ(second.q(0, 1), 5.5);
  EXPECT_EQ(first.updates(), 2);
  EXPECT_EQ(first.greedy_action(1), 1);
  EXPECT_EQ(second.greedy_action(0), 1);
}

TEST(SingleQ, RateOneOverNAveragesTheTargetsOfEachVisit) {
  const ToyChainGame game;
  SingleQAgent agent(game, HandConfig(/*alpha=*/0.0), 1, 0, 0);
  Feed(agent, 1, {1, 0}, 2, 10.0, 0.0, true);  // n = 1: alpha 1
  EXPECT_DOUBLE_EQ(agent.q(1, 1), 10.0);
  Feed(agent, 1, {1, 1}, 2, 4.0, 0.0, true);  // n = 2: alpha 1/2
  EXPECT_DOUBLE_EQ(agent.q(1, 1), 7.0);
  Feed(agent, 1, {1, 0}, 2, 1.0, 0.0, true);  // n = 3: the mean of 10, 4, 1
  EXPECT_DOUBLE_EQ(agent.q(1, 1), 5.0);
}

// After the goal step, agent 1's model of s1 is Q1 = [[0, 0], [0, 5]],
// Q2 = [[0, 0], [0, 10]]: equilibria (1, 1) worth (5, 10) and the weak (0, 0)
// worth (0, 0). Lemke-Howson from label 0 ends at (1, 1) (by hand: x0 enters, the
// lexicographic test drops r1, y1 enters and drops s1, x1 enters and drops x0), so
// "first" values s1 at (5, 10); (0, 0) is found next, so "second" values it 0.
TEST(NashQ, OneUpdateMovesBothTablesTowardTheSelectedEquilibrium) {
  const ToyChainGame game;
  const RunConfig config = HandConfig(0.5);
  NashQAgent first(game, config, NashSelection::kFirst, 1, 0, 0);
  NashQAgent second(game, config, NashSelection::kSecond, 1, 0, 0);
  NashQAgent best(game, config, NashSelection::kBestExpected, 1, 0, 1);
  for (NashQAgent* agent : {&first, &second, &best}) FeedGoalThenBootstrap(*agent);
  EXPECT_DOUBLE_EQ(first.q(0, 1, 1, 1), 5.0);
  EXPECT_DOUBLE_EQ(first.q(1, 1, 1, 1), 10.0);
  EXPECT_DOUBLE_EQ(first.q(0, 0, 0, 1), 0.5 * (1.0 + 0.9 * 5.0));
  EXPECT_DOUBLE_EQ(first.q(1, 0, 0, 1), 0.5 * (2.0 + 0.9 * 10.0));
  EXPECT_DOUBLE_EQ(second.q(0, 0, 0, 1), 0.5 * 1.0);
  EXPECT_DOUBLE_EQ(second.q(1, 0, 0, 1), 0.5 * 2.0);
  // Best-expected for agent 2 takes the equilibrium worth 10 to itself.
  EXPECT_DOUBLE_EQ(best.q(1, 0, 0, 1), 0.5 * (2.0 + 0.9 * 10.0));
  EXPECT_EQ(first.updates(), 4);  // two entries per step
  EXPECT_EQ(first.greedy_action(1), 1);
  EXPECT_DOUBLE_EQ(first.policy_entropy(1), 0.0);  // a pure equilibrium
}

TEST(NashQ, BestExpectedBreaksOwnPayoffTiesByTheOthersPayoff) {
  // Row player gets 1 at both pure equilibria; the column player 1 or 3.
  Eigen::MatrixXd A(2, 2), B(2, 2);
  A << 1, 0, 0, 1;
  B << 1, 0, 0, 3;
  const BimatrixEquilibrium e = SelectEquilibrium(A, B, NashSelection::kBestExpected, 0);
  EXPECT_NEAR(e.value1, 1.0, 1e-12);
  EXPECT_NEAR(e.value2, 3.0, 1e-12);
}

TEST(NashQ, RejectsGamesWithoutExactlyTwoPlayers) {
  const ToyChainGame three(3);
  EXPECT_THROW(NashQAgent(three, RunConfig{}, NashSelection::kFirst, 1, 0, 0), UsageError);
  EXPECT_THROW(ParseNashSelection("third"), UsageError);
}

TEST(NashBargaining, OneUpdateUsesTheProductMaximisingJointAction) {
  const ToyChainGame game;
  NashBargainingAgent agent(game, HandConfig(0.5), 1, 0, 0);
  FeedGoalThenBootstrap(agent);
  // At s1 only (1, 1) has a positive product (5 * 10), so V(s1) = (5, 10).
  EXPECT_EQ(agent.bargain(1), 3);
  EXPECT_DOUBLE_EQ(agent.q(0, 0, 1), 0.5 * (1.0 + 0.9 * 5.0));
  EXPECT_DOUBLE_EQ(agent.q(1, 0, 1), 0.5 * (2.0 + 0.9 * 10.0));
  EXPECT_EQ(agent.greedy_action(1), 1);
  EXPECT_EQ(agent.updates(), 4);
}

TEST(NashBargaining, FallsBackToTheLargestSumWhenNoJointActionMeetsTheDisagreementPoint) {
  const ToyChainGame game;
  RunConfig config = HandConfig(1.0);
  NashBargainingAgent zero(game, config, 1, 0, 0);
  config.disagreement = 4.0;
  NashBargainingAgent high(game, config, 1, 0, 0);
  for (NashBargainingAgent* agent : {&zero, &high}) {
    Feed(*agent, 1, {0, 0}, 2, 8.0, -1.0, true);  // Q(s1, (0, 0)) = (8, -1)
    Feed(*agent, 1, {1, 1}, 2, 3.0, 3.0, true);   // Q(s1, (1, 1)) = (3, 3)
  }
  // d = 0: (0, 0) is not individually rational (-1 < 0); (1, 1) has product 9.
  EXPECT_EQ(zero.bargain(1), 3);
  // d = 4: nothing reaches (4, 4); the largest sum is (0, 0)'s 7.
  EXPECT_EQ(high.bargain(1), 0);
  EXPECT_EQ(high.greedy_action(1), 0);
}

TEST(QConfig, RejectsRatesOutsideTheirRange) {
  const ToyChainGame game;
  RunConfig config;
  config.alpha = 1.5;
  EXPECT_THROW(SingleQAgent(game, config, 1, 0, 0), UsageError);
  config = RunConfig{};
  config.gamma = -0.1;
  EXPECT_THROW(SingleQAgent(game, config, 1, 0, 0), UsageError);
}

}  // namespace
}  // namespace lamas
