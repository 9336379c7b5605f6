#include "common/algorithms/la_learner.hpp"

#include "common/core/error.hpp"

namespace lamas {

std::optional<LaVariant> LaVariantByName(const std::string& name) {
  if (name == "basic") return LaVariant{/*use_entropy=*/false, /*use_dummies=*/false};
  if (name == "stigmergy") return LaVariant{/*use_entropy=*/false, /*use_dummies=*/true};
  if (name == "entropy") return LaVariant{/*use_entropy=*/true, /*use_dummies=*/false};
  if (name == "proposed") return LaVariant{/*use_entropy=*/true, /*use_dummies=*/true};
  return std::nullopt;
}

namespace {

int DummyGroupsFor(const MarkovGame& game, const RunConfig& config, LaVariant variant) {
  const int groups = ResolveDummyStates(game, config.dummy_states);
  return variant.use_dummies ? groups : 0;
}

}  // namespace

LaLearner::LaLearner(GamePtr game, const RunConfig& config, LaVariant variant, std::uint64_t seed,
                     int run)
    : game_(std::move(game)),
      config_(config),
      params_(LaParamsFromConfig(config, variant, *game_)),
      rng_(seed, static_cast<std::uint64_t>(run)),
      table_(*game_),
      dummies_(*game_, DummyGroupsFor(*game_, config, variant), config.dummy_mode, rng_),
      random_starts_(game_->random_start_states()) {
  if (config.max_steps < 1) throw UsageError("--max-steps must be >= 1");
  if (config.normalization == Normalization::kCumulative) history_.emplace(table_.num_automata());
  pending_.reserve(static_cast<std::size_t>(dummies_.num_groups() + 1) * game_->num_agents());
}

StateId LaLearner::episode_start() {
  if (config_.start == StartMode::kFixed) return game_->start_state();
  LAMAS_CHECK(!random_starts_.empty(), "the game has no random start states");
  return random_starts_[rng_.below(random_starts_.size(), step_, Stream::kStartState, 0, 0)];
}

ActorMove LaLearner::step(StateId state, EpisodeMetrics& metrics) {
  pending_.clear();
  RewardHistory* history = history_ ? &*history_ : nullptr;
  const ActorMove real = PlayActor(*game_, table_, rng_, step_, /*actor=*/0, state);
  AppendReinforcements(*game_, table_, real, params_, history, pending_);
  dummies_.acting_groups(state, acting_);
  for (int g : acting_) {
    const ActorMove dummy = PlayActor(*game_, table_, rng_, step_, g + 1, dummies_.positions()[g]);
    AppendReinforcements(*game_, table_, dummy, params_, history, pending_);
    dummies_.advance(g, dummy.outcome.next,
                     table_.automaton(dummy.outcome.next, 0) == kNoAutomaton, step_);
  }
  dummies_.restart_blocked(step_);
  ApplyUpdates(pending_, params_.scheme, table_);
  metrics.la_updates += static_cast<std::int64_t>(pending_.size());
  ++step_;
  return real;
}

EpisodeMetrics LaLearner::run_episode(int /*episode*/) {
  EpisodeMetrics metrics;
  StateId state = episode_start();
  while (metrics.steps < config_.max_steps && !game_->is_terminal(state)) {
    const ActorMove move = step(state, metrics);
    ++metrics.steps;
    for (int i = 0; i < game_->num_agents(); ++i) metrics.reward[i] += move.outcome.reward[i];
    metrics.collisions += move.outcome.collision ? 1 : 0;
    state = move.outcome.next;
  }
  const AutomatonId start = table_.automaton(game_->start_state(), 0);
  metrics.start_entropy = start == kNoAutomaton ? 0.0 : table_.entropy(start);
  metrics.general_entropy = table_.mean_entropy();
  params_.K += config_.K_growth;
  return metrics;
}

JointPolicy GreedyPolicy(const MarkovGame& game, const ProbabilityTable& table) {
  JointPolicy policy(game.num_states(), game.num_agents());
  for (AutomatonId id = 0; id < table.num_automata(); ++id) {
    policy.set_action(table.state_of(id), table.agent_of(id), GreedyAction(table.probabilities(id)));
  }
  return policy;
}

JointPolicy LaLearner::greedy_policy() const { return GreedyPolicy(*game_, table_); }

}  // namespace lamas
