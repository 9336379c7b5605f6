#include "common/eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/core/error.hpp"
#include "common/games/grid_games.hpp"
#include "tests/eval/grid_policies.hpp"
#include "tests/eval/scripted_game.hpp"

namespace lamas {
namespace {

using namespace lamas::testing;  // NOLINT: test vocabulary (Move shorthands, tables)

// s0 -> s1 -> s2 -> end (s3), one action each, two agents.
ScriptedGame ThreeStateChain(double return_probability) {
  ScriptedGame game(2, 4);
  for (StateId s = 0; s < 3; ++s) game.set_actions(s, {1, 1});
  game.set_all_outcomes(0, {Step(1, {1.0, 0.0})});
  game.set_all_outcomes(1, {Step(2, {0.0, 2.0})});
  if (return_probability == 0.0) {
    game.set_all_outcomes(2, {Step(3, {10.0, 5.0})});
  } else {
    game.set_all_outcomes(2, {Step(3, {10.0, 5.0}, 1.0 - return_probability),
                              Step(0, {0.0, 0.0}, return_probability)});
  }
  return game;
}

JointPolicy FirstActions(const MarkovGame& game) {
  JointPolicy policy(game.num_states(), game.num_agents());
  for (StateId s : NonTerminalStates(game)) {
    for (int i = 0; i < game.num_agents(); ++i) policy.set_action(s, i, 0);
  }
  return policy;
}

TEST(PolicyValue, SolvesADeterministicThreeStateChainByHand) {
  const ScriptedGame game = ThreeStateChain(0.0);
  // Rewards are paid on transitions: V = r0 + g r1 + g^2 r2.
  const std::vector<double> v = PolicyValue(game, FirstActions(game), 0, 0.9);
  EXPECT_NEAR(v[0], 1.0 + 0.81 * 10.0, 1e-12);
  EXPECT_NEAR(v[1], 0.9 * 2.0 + 0.81 * 5.0, 1e-12);
}

TEST(PolicyValue, SolvesAStochasticChainWithAReturnLoopByHand) {
  const ScriptedGame game = ThreeStateChain(0.5);
  // V0 = 1 + 0.9 V1, V1 = 0.9 V2, V2 = 0.5 * 10 + 0.5 * 0.9 V0  =>  V0 = 5.05 / 0.6355.
  const std::vector<double> v = PolicyValue(game, FirstActions(game), 0, 0.9);
  EXPECT_NEAR(v[0], 5.05 / 0.6355, 1e-12);
  EXPECT_NEAR(PolicyValue(game, FirstActions(game), 2, 0.9)[0], 5.0 + 0.45 * v[0], 1e-12);
}

TEST(PolicyValue, IsZeroFromATerminalState) {
  const ScriptedGame game = ThreeStateChain(0.0);
  EXPECT_EQ(PolicyValue(game, FirstActions(game), 3), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(BestResponseValue(game, FirstActions(game), 1, 3), 0.0);
}

TEST(PolicyValue, ALoopThatCollidesForeverGetsItsDiscountedPenalty) {
  ScriptedGame game(2, 1);
  game.set_actions(0, {1, 1});
  game.set_all_outcomes(0, {Step(0, {-1.0, -1.0})});
  const std::vector<double> v = PolicyValue(game, FirstActions(game), 0);
  EXPECT_NEAR(v[0], -100.0, 1e-9);  // -1 / (1 - 0.99)
  EXPECT_NEAR(v[1], -100.0, 1e-9);
}

TEST(PolicyValue, IgnoresStatesThePolicyNeverReaches) {
  // s1 has no scripted outcomes: touching it would throw.
  ScriptedGame game(1, 3);
  game.set_actions(0, {2});
  game.set_actions(1, {1});
  game.set_outcomes(0, {0}, {Step(2, {3.0})});
  EXPECT_NEAR(PolicyValue(game, FirstActions(game), 0)[0], 3.0, 1e-12);
}

TEST(PolicyValue, RejectsAPolicyWithoutAnActionInAReachableState) {
  const ScriptedGame game = ThreeStateChain(0.0);
  JointPolicy policy = FirstActions(game);
  policy.set_action(1, 1, kNoAction);
  EXPECT_THROW(PolicyValue(game, policy, 0), ContractViolation);
}

// A ring of `size` states; "walk" (action 0) pays 1 from even states and 0 from odd
// ones, "cash out" (action 1) ends the game paying 60 from odd states, 0 from even.
ScriptedGame CashOutRing(int size) {
  ScriptedGame game(1, size + 1);
  for (StateId s = 0; s < size; ++s) {
    game.set_actions(s, {2});
    game.set_outcomes(s, {0}, {Step((s + 1) % size, {s % 2 == 0 ? 1.0 : 0.0})});
    game.set_outcomes(s, {1}, {Step(size, {s % 2 == 1 ? 60.0 : 0.0})});
  }
  return game;
}

TEST(PolicyValue, ValueIterationAboveTheDirectSolveLimitMatchesTheExactSolve) {
  // Walking forever pays 1 every second step: 1 / (1 - g^2) from an even state.
  const double exact = 1.0 / (1.0 - 0.99 * 0.99);
  const ScriptedGame small = CashOutRing(50);    // LU
  const ScriptedGame large = CashOutRing(2500);  // value iteration
  EXPECT_NEAR(PolicyValue(small, FirstActions(small), 0)[0], exact, 1e-10);
  // Sweeps stop at a change below 1e-10, i.e. within 1e-8 of the fixed point.
  EXPECT_NEAR(PolicyValue(large, FirstActions(large), 0)[0], exact, 1e-7);
}

TEST(BestResponseValue, FindsTheCashOutOneStepAwayOnSmallAndLargeRings) {
  // Walk once (+1), cash out at the odd state: 1 + 0.99 * 60 = 60.4 > 50.25.
  const ScriptedGame small = CashOutRing(50);
  const ScriptedGame large = CashOutRing(2500);
  EXPECT_NEAR(BestResponseValue(small, FirstActions(small), 0, 0), 60.4, 1e-10);
  EXPECT_NEAR(BestResponseValue(large, FirstActions(large), 0, 0), 60.4, 1e-7);
}

// The repeated prisoner's dilemma as a one-state game (C = 0, D = 1).
ScriptedGame PrisonersDilemma() {
  ScriptedGame game(2, 1);
  game.set_actions(0, {2, 2});
  game.set_outcomes(0, {0, 0}, {Step(0, {3.0, 3.0})});
  game.set_outcomes(0, {0, 1}, {Step(0, {0.0, 5.0})});
  game.set_outcomes(0, {1, 0}, {Step(0, {5.0, 0.0})});
  game.set_outcomes(0, {1, 1}, {Step(0, {1.0, 1.0})});
  return game;
}

JointPolicy OneStatePolicy(int row, int column) {
  JointPolicy policy(1, 2);
  policy.set_action(0, 0, row);
  policy.set_action(0, 1, column);
  return policy;
}

TEST(JudgePolicy, MutualDefectionIsAPureNashEquilibriumWithZeroNashConv) {
  const PolicyJudgement j = JudgePolicy(PrisonersDilemma(), OneStatePolicy(1, 1), 0);
  EXPECT_NEAR(j.value[0], 100.0, 1e-9);
  EXPECT_NEAR(j.best_response[1], 100.0, 1e-9);
  EXPECT_LE(j.nash_conv, 1e-9);
}

TEST(JudgePolicy, MutualCooperationHasNashConvOfTwoDefectionGains) {
  // Each agent gains (5 - 3) / (1 - 0.99) = 200 by defecting forever.
  const PolicyJudgement j = JudgePolicy(PrisonersDilemma(), OneStatePolicy(0, 0), 0);
  EXPECT_NEAR(j.value[0], 300.0, 1e-9);
  EXPECT_NEAR(j.best_response[0], 500.0, 1e-9);
  EXPECT_NEAR(j.best_response[1], 500.0, 1e-9);
  EXPECT_NEAR(j.nash_conv, 400.0, 1e-8);
}

// Two states, two agents with two actions each, stochastic moves between them and
// to the end: small enough to judge every one of its 256 deterministic policies.
ScriptedGame TwoStateGame() {
  ScriptedGame game(2, 3);
  for (StateId s = 0; s < 2; ++s) {
    game.set_actions(s, {2, 2});
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        const double p = 0.2 + 0.3 * a + 0.1 * b + 0.1 * s;
        game.set_outcomes(s, {a, b},
                          {Step(1 - s, {1.0 * a - b + s, 2.0 * b - a}, p),
                           Step(s, {-0.5 * s, 0.5 * a * b}, 0.5 * (1.0 - p)),
                           Step(2, {3.0 * (a == b), 4.0 * (a != b) - s}, 0.5 * (1.0 - p))});
      }
    }
  }
  return game;
}

TEST(JudgePolicy, BestResponseIsNeverBelowThePolicyValueOnEveryPolicy) {
  const ScriptedGame game = TwoStateGame();
  int equilibria = 0;
  for (int code = 0; code < 16; ++code) {
    JointPolicy policy(3, 2);
    for (int bit = 0; bit < 4; ++bit) policy.set_action(bit / 2, bit % 2, (code >> bit) & 1);
    const PolicyJudgement j = JudgePolicy(game, policy, 0);
    double gains = 0.0;
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(j.best_response[i], j.value[i]);
      EXPECT_GE(BestResponseValue(game, policy, i, 0), j.value[i] - 1e-12);
      gains += j.best_response[i] - j.value[i];
    }
    EXPECT_NEAR(j.nash_conv, gains, 1e-12);
    equilibria += j.nash_conv <= 1e-9;
  }
  // The test must be able to tell policies apart: some are equilibria, some not.
  EXPECT_GT(equilibria, 0);
  EXPECT_LT(equilibria, 16);
}

TEST(BestResponseValue, MatchesBruteForceOverTheAgentsOwnPolicies) {
  const ScriptedGame game = TwoStateGame();
  for (int agent = 0; agent < 2; ++agent) {
    JointPolicy policy(3, 2);
    for (StateId s = 0; s < 2; ++s) policy.set_action(s, 1 - agent, 1);
    double best = -1e300;
    for (int own = 0; own < 4; ++own) {
      for (StateId s = 0; s < 2; ++s) policy.set_action(s, agent, (own >> s) & 1);
      best = std::max(best, PolicyValue(game, policy, 0)[agent]);
    }
    EXPECT_NEAR(BestResponseValue(game, policy, agent, 0), best, 1e-10);
  }
}

// H&W: "v1(s0) = 0 + 0.99 * 0 + 0.99^2 * 0 + 0.99^3 * 100 = 97.0".
constexpr double kFourSteps = 0.99 * 0.99 * 0.99 * 100.0;
constexpr double kThreeSteps = 0.99 * 0.99 * 100.0;

// Q(s, joint) = sum over outcomes of p (r + g V(next)) with the policy after it.
double QValue(const MarkovGame& game, const JointPolicy& policy, StateId s, std::vector<int> joint,
              int agent) {
  std::vector<Outcome> out;
  game.outcomes(s, joint, out);
  double q = 0.0;
  for (const Outcome& o : out) {
    q += o.probability *
         (o.reward[agent] + kEvaluationGamma * PolicyValue(game, policy, o.next)[agent]);
  }
  return q;
}

TEST(JudgePolicy, GG1TableThreePolicyIsWorth97ForEachAgentWithZeroNashConv) {
  const GamePtr gg1 = MakeGG1();
  const PolicyJudgement j =
      JudgePolicy(*gg1, CellPolicy(gg1, {kGG1Agent1, kGG1Agent2}), gg1->start_state());
  EXPECT_NEAR(j.value[0], 97.0299, 1e-9);
  EXPECT_NEAR(j.value[1], kFourSteps, 1e-9);
  EXPECT_NEAR(j.best_response[0], kFourSteps, 1e-9);
  EXPECT_NEAR(j.best_response[1], kFourSteps, 1e-9);
  EXPECT_LE(j.nash_conv, 1e-9);
}

TEST(JudgePolicy, GG1TableFourQValuesAtTheStart) {
  // Left = 0 / Up = 1 for agent 2 at cell 2; Right = 0 / Up = 1 for agent 1 at cell 0.
  const GamePtr gg1 = MakeGG1();
  const JointPolicy policy = CellPolicy(gg1, {kGG1Agent1, kGG1Agent2});
  const StateId s0 = gg1->start_state();
  // (Right, Left): both bounce back from cell 1, -1 + 0.99 * 97.03 = 95.06.
  EXPECT_NEAR(QValue(*gg1, policy, s0, {0, 0}, 0), -1.0 + 0.99 * kFourSteps, 1e-9);
  EXPECT_NEAR(QValue(*gg1, policy, s0, {0, 0}, 1), 95.0596, 1e-4);
  EXPECT_NEAR(QValue(*gg1, policy, s0, {0, 1}, 0), kFourSteps, 1e-9);
  EXPECT_NEAR(QValue(*gg1, policy, s0, {1, 0}, 1), kFourSteps, 1e-9);
  EXPECT_NEAR(QValue(*gg1, policy, s0, {1, 1}, 0), kFourSteps, 1e-9);
}

TEST(JudgePolicy, GG1PoliciesThatNeverArriveAreWorthTheirLoop) {
  const GamePtr gg1 = MakeGG1();
  // Both shuttle Up and Down (0 <-> 3, 2 <-> 5) without meeting: worth 0, and
  // either agent could instead walk Up Up Right Right (or Left Left) for 97.03.
  const CellMoves shuttle = {U, U, U, D, D, D, R, L, L};
  const PolicyJudgement idle =
      JudgePolicy(*gg1, CellPolicy(gg1, {shuttle, shuttle}), gg1->start_state());
  EXPECT_NEAR(idle.value[0], 0.0, 1e-12);
  EXPECT_NEAR(idle.value[1], 0.0, 1e-12);
  EXPECT_NEAR(idle.nash_conv, 2.0 * kFourSteps, 1e-9);
  // Both aim at cell 1 forever: -1 per step, -1 / (1 - 0.99).
  const PolicyJudgement bump =
      JudgePolicy(*gg1, CellPolicy(gg1, {kGG2Centre, kGG2Centre}), gg1->start_state());
  EXPECT_NEAR(bump.value[0], -100.0, 1e-9);
  EXPECT_GT(bump.nash_conv, 100.0);
}

TEST(JudgePolicy, GG2CentrePlusBarrierMatchesTableFiveWithZeroNashConv) {
  // Table 5 (Right, Up) = (98, 49): the centre agent arrives in three steps, the
  // barrier agent only if its first Up succeeds (probability 0.5).
  const GamePtr gg2 = MakeGG2();
  const PolicyJudgement j =
      JudgePolicy(*gg2, CellPolicy(gg2, {kGG2Centre, kGG2Barrier}), gg2->start_state());
  EXPECT_NEAR(j.value[0], kThreeSteps, 1e-9);
  EXPECT_NEAR(j.value[1], 0.5 * kThreeSteps, 1e-9);
  EXPECT_NEAR(j.value[0], 98.0, 0.05);
  EXPECT_NEAR(j.value[1], 49.0, 0.05);
  EXPECT_LE(j.nash_conv, 1e-9);
  const PolicyJudgement mirrored =
      JudgePolicy(*gg2, CellPolicy(gg2, {kGG2Barrier, kGG2Centre}), gg2->start_state());
  EXPECT_NEAR(mirrored.value[0], 0.5 * kThreeSteps, 1e-9);
  EXPECT_NEAR(mirrored.value[1], kThreeSteps, 1e-9);
  EXPECT_LE(mirrored.nash_conv, 1e-9);
}

}  // namespace
}  // namespace lamas
