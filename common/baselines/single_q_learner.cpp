#include "common/baselines/single_q_learner.hpp"

#include <algorithm>

namespace lamas {

SingleQAgent::SingleQAgent(const MarkovGame& game, const RunConfig& config, std::uint64_t seed,
                           int run, int agent)
    : config_(config),
      agent_(agent),
      q_(game, /*joint=*/false, /*layers=*/1, agent),
      explorer_(game, config, seed, run, agent) {
  ValidateQConfig(config);
}

int SingleQAgent::choose(StateId s, std::uint64_t step) {
  return explorer_.choose(s, step, [&] { return greedy_action(s); });
}

void SingleQAgent::observe(const StepView& view) {
  const StateId next = view.outcome->next;
  double future = 0.0;
  if (!view.ended) {
    const auto row = q_.row(0, next);
    future = *std::max_element(row.begin(), row.end());
  }
  const int a = view.joint[agent_];
  const double alpha = LearningRate(config_, q_.bump_count(view.state, a));
  double& q = q_.at(0, view.state, a);
  q = (1.0 - alpha) * q + alpha * (view.outcome->reward[agent_] + config_.gamma * future);
  ++updates_;
}

int SingleQAgent::greedy_action(StateId s) const { return ArgmaxLowest(q_.row(0, s)); }

std::unique_ptr<Learner> MakeSingleQLearner(GamePtr game, const RunConfig& config,
                                            std::uint64_t seed, int run) {
  std::vector<std::unique_ptr<AgentRule>> agents;
  for (int i = 0; i < game->num_agents(); ++i) {
    agents.push_back(std::make_unique<SingleQAgent>(*game, config, seed, run, i));
  }
  return std::make_unique<PerAgentLearner>(std::move(game), config, seed, run, std::move(agents));
}

}  // namespace lamas
