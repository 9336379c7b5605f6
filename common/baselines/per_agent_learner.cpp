#include "common/baselines/per_agent_learner.hpp"

#include "common/core/error.hpp"

namespace lamas {

PerAgentLearner::PerAgentLearner(GamePtr game, const RunConfig& config, std::uint64_t seed, int run,
                                 std::vector<std::unique_ptr<AgentRule>> agents)
    : game_(game), runner_(std::move(game), config, seed, run), agents_(std::move(agents)) {
  LAMAS_CHECK(static_cast<int>(agents_.size()) == game_->num_agents(), "one rule per agent");
}

EpisodeMetrics PerAgentLearner::run_episode(int /*episode*/) {
  std::int64_t updates_before = 0;
  for (const auto& a : agents_) updates_before += a->updates();
  EpisodeMetrics metrics = runner_.run(
      [&](StateId s, std::uint64_t step, std::span<int> joint) {
        for (std::size_t i = 0; i < agents_.size(); ++i) joint[i] = agents_[i]->choose(s, step);
      },
      [&](const StepView& view) {
        for (const auto& a : agents_) a->observe(view);
      });
  for (const auto& a : agents_) metrics.la_updates += a->updates();
  metrics.la_updates -= updates_before;
  const StateId start = game_->start_state();
  metrics.start_entropy = game_->is_terminal(start) ? 0.0 : agents_[0]->policy_entropy(start);
  return metrics;
}

JointPolicy PerAgentLearner::greedy_policy() const {
  JointPolicy policy(game_->num_states(), game_->num_agents());
  for (StateId s : NonTerminalStates(*game_)) {
    for (int i = 0; i < game_->num_agents(); ++i)
      policy.set_action(s, i, agents_[i]->greedy_action(s));
  }
  return policy;
}

void PerAgentLearner::hash_table(Sha256& sha) const {
  for (const auto& a : agents_) a->hash_table(sha);
}

}  // namespace lamas
