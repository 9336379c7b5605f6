// File: single_q_learner.hpp
// Single-agent Q-learning (Watkins & Dayan 1992; Hu & Wellman 2003 eq. 4), the
// "Single" learner of the seed paper's Tables 1-2: each agent keeps Q(s, a) over
// its own actions only and ignores the others,
//   Q(s, a) <- (1 - alpha) Q(s, a) + alpha [r + gamma max_a' Q(s', a')],
// with max Q(s', .) = 0 when the step ended the episode (goal or terminal state).
// alpha and exploration as in q_common.hpp. Greedy action: argmax Q(s, .), ties to
// the lowest index. Works for any number of agents.
//
// Example:
//   RunConfig config;
//   config.alpha = 0;  config.explore_uniform = true;  config.start = StartMode::kRandom;
//   auto learner = MakeSingleQLearner(MakeGG1(), config, /*seed=*/1, /*run=*/0);
#pragma once

#include <memory>

#include "common/baselines/per_agent_learner.hpp"
#include "common/baselines/q_common.hpp"

namespace lamas {

class SingleQAgent : public AgentRule {
 public:
  SingleQAgent(const MarkovGame& game, const RunConfig& config, std::uint64_t seed, int run,
               int agent);

  int choose(StateId s, std::uint64_t step) override;
  void observe(const StepView& view) override;
  int greedy_action(StateId s) const override;
  // Q(s, a) for every state id ascending, own actions in order.
  void hash_table(Sha256& sha) const override { q_.hash_into(sha); }

  double q(StateId s, int action) const { return q_.at(0, s, action); }

 private:
  RunConfig config_;
  int agent_;
  QTable q_;
  Explorer explorer_;
};

std::unique_ptr<Learner> MakeSingleQLearner(GamePtr game, const RunConfig& config,
                                            std::uint64_t seed, int run);

}  // namespace lamas
