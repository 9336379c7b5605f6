// File: nash_bargaining_learner.hpp
// Nash bargaining Q-learning (Qiao, Rozenblit, Szidarovszky & Yang, WSC 2006; seed
// paper Eq. 4): Nash-Q's structure, with the stage-game value taken at the Nash
// bargaining solution instead of an equilibrium. Each agent keeps Q_1..Q_n over
// joint actions and, for the next state s', picks
//   a* = argmax over joint actions a with Q_j(s', a) >= d for every j
//        of prod_j (Q_j(s', a) - d),
// d = config.disagreement (0 by default, which is the seed paper's "max of the
// product of Q-values"); ties go to the earliest joint action (agent 1 slowest).
// If no joint action has every Q_j >= d (e.g. only collisions with Q = -1 left),
// a* falls back to the argmax of the sum of the Q_j. Then
//   Q_j(s, a) <- (1 - alpha) Q_j(s, a) + alpha [r_j + gamma Q_j(s', a*)],
// with 0 for Q_j(s', a*) when the step ended the episode. Greedy action: the
// agent's part of a* at s. alpha and exploration as in q_common.hpp. Any number of
// agents.
//
// Example:
//   RunConfig config;  // alpha 0.1, gamma 0.99, epsilon-greedy 0.1, d = 0
//   auto learner = MakeNashBargainingLearner(MakeGG1(), config, /*seed=*/1, /*run=*/0);
#pragma once

#include <memory>

#include "common/baselines/per_agent_learner.hpp"
#include "common/baselines/q_common.hpp"

namespace lamas {

class NashBargainingAgent : public AgentRule {
 public:
  NashBargainingAgent(const MarkovGame& game, const RunConfig& config, std::uint64_t seed, int run,
                      int agent);

  int choose(StateId s, std::uint64_t step) override;
  void observe(const StepView& view) override;
  int greedy_action(StateId s) const override;
  // Q_1, ..., Q_n, each over state ids ascending, joint actions (agent 1 slowest).
  void hash_table(Sha256& sha) const override { q_.hash_into(sha); }

  // The bargaining joint action a* at non-terminal s, as its JointIndex.
  int bargain(StateId s) const;
  double q(int layer, StateId s, int joint_index) const { return q_.at(layer, s, joint_index); }

 private:
  const MarkovGame* game_;
  RunConfig config_;
  int agent_;
  QTable q_;
  Explorer explorer_;
};

std::unique_ptr<Learner> MakeNashBargainingLearner(GamePtr game, const RunConfig& config,
                                                   std::uint64_t seed, int run);

}  // namespace lamas
