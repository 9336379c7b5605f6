#include "common/baselines/nash_bargaining_learner.hpp"

#include <cmath>
#include <limits>

#include "common/core/error.hpp"

namespace lamas {

NashBargainingAgent::NashBargainingAgent(const MarkovGame& game, const RunConfig& config,
                                         std::uint64_t seed, int run, int agent)
    : game_(&game),
      config_(config),
      agent_(agent),
      q_(game, /*joint=*/true, /*layers=*/game.num_agents()),
      explorer_(game, config, seed, run, agent) {
  ValidateQConfig(config);
  if (!std::isfinite(config.disagreement)) throw ParameterError("disagreement", "must be finite");
}

int NashBargainingAgent::bargain(StateId s) const {
  const int n = game_->num_agents();
  const double d = config_.disagreement;
  int best = -1;
  double best_product = -std::numeric_limits<double>::infinity();
  int best_sum_at = 0;
  double best_sum = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < q_.width(s); ++k) {
    double product = 1.0;
    double sum = 0.0;
    bool rational = true;  // every agent gets at least its disagreement payoff
    for (int j = 0; j < n; ++j) {
      const double v = q_.at(j, s, k);
      rational = rational && v >= d;
      product *= v - d;
      sum += v;
    }
    if (rational && product > best_product) {
      best = k;
      best_product = product;
    }
    if (sum > best_sum) {
      best_sum_at = k;
      best_sum = sum;
    }
  }
  return best >= 0 ? best : best_sum_at;
}

int NashBargainingAgent::choose(StateId s, std::uint64_t step) {
  return explorer_.choose(s, step, [&] { return greedy_action(s); });
}

void NashBargainingAgent::observe(const StepView& view) {
  const int n = game_->num_agents();
  const int next_star = view.ended ? -1 : bargain(view.outcome->next);
  const int k = JointIndex(*game_, view.state, view.joint);
  const double alpha = LearningRate(config_, q_.bump_count(view.state, k));
  for (int j = 0; j < n; ++j) {
    const double future = next_star < 0 ? 0.0 : q_.at(j, view.outcome->next, next_star);
    double& q = q_.at(j, view.state, k);
    q = (1.0 - alpha) * q + alpha * (view.outcome->reward[j] + config_.gamma * future);
  }
  updates_ += n;
}

int NashBargainingAgent::greedy_action(StateId s) const {
  return ActionInJoint(*game_, s, bargain(s), agent_);
}

std::unique_ptr<Learner> MakeNashBargainingLearner(GamePtr game, const RunConfig& config,
                                                   std::uint64_t seed, int run) {
  std::vector<std::unique_ptr<AgentRule>> agents;
  for (int i = 0; i < game->num_agents(); ++i) {
    agents.push_back(std::make_unique<NashBargainingAgent>(*game, config, seed, run, i));
  }
  return std::make_unique<PerAgentLearner>(std::move(game), config, seed, run, std::move(agents));
}

}  // namespace lamas
