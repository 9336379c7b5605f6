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
      driver_(*game_, config_, rng_) {
  if (config.normalization == Normalization::kCumulative) history_.emplace(table_.num_automata());
  pending_.reserve(static_cast<std::size_t>(dummies_.num_groups() + 1) * game_->num_agents());
}

ActorMove LaLearner::step(std::int64_t& updates) {
  const StateId state = driver_.state();
  const std::uint64_t t = driver_.step();  // the randomness key
  params_.entropy.set_K(driver_.K());
  pending_.clear();
  RewardHistory* history = history_ ? &*history_ : nullptr;
  const StepDraws draws(rng_, t, game_->num_agents());
  const ActorMove real = PlayActor(*game_, table_, draws, /*actor=*/0, state);
  AppendReinforcements(*game_, table_, real, params_, history, pending_);
  dummies_.acting_groups(state, acting_);
  for (int g : acting_) {
    const ActorMove dummy = PlayActor(*game_, table_, draws, g + 1, dummies_.positions()[g]);
    AppendReinforcements(*game_, table_, dummy, params_, history, pending_);
    dummies_.advance(g, dummy.outcome.next,
                     table_.automaton(dummy.outcome.next, 0) == kNoAutomaton, t);
  }
  dummies_.restart_blocked(t);
  ApplyUpdates(pending_, params_.scheme, table_);
  updates = static_cast<std::int64_t>(pending_.size());
  return real;
}

EpisodeMetrics LaLearner::run_episode(int episode) {
  LAMAS_CHECK(episode == driver_.episode(), "episodes are played in order");
  while (!driver_.episode_over()) {
    std::int64_t updates = 0;
    const ActorMove move = step(updates);
    driver_.record_step(move, updates);
  }
  return driver_.finish_episode(table_);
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
