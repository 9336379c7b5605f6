#include "common/baselines/abtahi_learner.hpp"

#include "common/algorithms/la_learner.hpp"
#include "common/core/error.hpp"

namespace lamas {

AbtahiLearner::AbtahiLearner(GamePtr game, const RunConfig& config, std::uint64_t seed, int run)
    : game_(game),
      scheme_{config.a, config.b},
      runner_(std::move(game), config, seed, run),
      rng_(seed, static_cast<std::uint64_t>(run)),
      table_(*game_),
      costs_(game_->num_agents()),
      paths_(game_->num_agents()) {
  ValidateScheme(scheme_);
  for (int j = 0; j < game_->num_agents(); ++j) {
    if (!(game_->reward_bounds(j).max > 0.0)) {
      throw UsageError("abtahi needs a positive goal reward (reward_bounds max) for agent " +
                       std::to_string(j + 1) + " of " + game_->name());
    }
  }
}

bool ReinforcePath(ProbabilityTable& table, const AutomatonPath& path, bool reached_goal, int steps,
                   double goal_reward, PathCost& cost, const LinearScheme& scheme) {
  bool reward = false;
  if (reached_goal) {
    const double cp = steps / goal_reward;
    reward = cp < cost.average;
    cost.average += (cp - cost.average) / ++cost.samples;
  }
  for (const auto& [id, action] : path) table.update(id, action, reward ? 0.0 : 1.0, scheme);
  return reward;
}

EpisodeMetrics AbtahiLearner::run_episode(int /*episode*/) {
  const int n = game_->num_agents();
  for (auto& path : paths_) path.clear();
  std::uint32_t last_goals = 0;
  EpisodeMetrics metrics = runner_.run(
      [&](StateId s, std::uint64_t step, std::span<int> joint) {
        for (int i = 0; i < n; ++i) {
          const AutomatonId id = table_.automaton(s, i);
          joint[i] =
              SelectAction(table_.probabilities(id), rng_.uniform(step, Stream::kBaseline, s, i));
          paths_[i].emplace_back(id, joint[i]);
        }
      },
      [&](const StepView& view) { last_goals = view.outcome->goal_mask; });
  for (int j = 0; j < n; ++j) {
    ReinforcePath(table_, paths_[j], (last_goals >> j) & 1u, metrics.steps,
                  game_->reward_bounds(j).max, costs_[j], scheme_);
    metrics.la_updates += static_cast<std::int64_t>(paths_[j].size());
  }
  const AutomatonId start = table_.automaton(game_->start_state(), 0);
  metrics.start_entropy = start == kNoAutomaton ? 0.0 : table_.entropy(start);
  metrics.general_entropy = table_.mean_entropy();
  return metrics;
}

JointPolicy AbtahiLearner::greedy_policy() const { return GreedyPolicy(*game_, table_); }

int AbtahiLearner::greedy_action(StateId s, int agent) const {
  return GreedyAction(table_, s, agent);
}

}  // namespace lamas
