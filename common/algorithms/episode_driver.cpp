#include "common/algorithms/episode_driver.hpp"

#include "common/core/error.hpp"

namespace lamas {

double KOfEpisode(const RunConfig& config, int episode) {
  double K = config.K;
  for (int e = 0; e < episode; ++e) K += config.K_growth;
  return K;
}

EpisodeDriver::EpisodeDriver(const MarkovGame& game, const RunConfig& config, const CounterRng& rng)
    : game_(&game), config_(&config), rng_(&rng), K_(config.K) {
  if (config.max_steps < 1) throw ParameterError("max_steps", "must be >= 1, got " + std::to_string(config.max_steps));
  if (config.start == StartMode::kRandom) {
    random_starts_ = game.random_start_states();
    if (random_starts_.empty()) throw ParameterError("start", "random: the game has no random start states");
  }
  position_.state = start_state();
}

StateId EpisodeDriver::start_state() const {
  if (config_->start == StartMode::kFixed) return game_->start_state();
  return random_starts_[rng_->below(random_starts_.size(), position_.step, Stream::kStartState, 0, 0)];
}

bool EpisodeDriver::episode_over() const {
  return position_.current.steps >= config_->max_steps || game_->is_terminal(position_.state);
}

bool EpisodeDriver::last_step_to(StateId next) const {
  return position_.current.steps + 1 >= config_->max_steps || game_->is_terminal(next);
}

void EpisodeDriver::record_step(const ActorMove& real, std::int64_t la_updates) {
  LAMAS_CHECK(!episode_over(), "a step after the episode ended");
  EpisodeMetrics& m = position_.current;
  ++m.steps;
  for (int i = 0; i < game_->num_agents(); ++i) m.reward[i] += real.outcome.reward[i];
  m.collisions += real.outcome.collision ? 1 : 0;
  m.la_updates += la_updates;
  position_.state = real.outcome.next;
  ++position_.step;
}

EpisodeMetrics EpisodeDriver::finish_episode(const ProbabilityTable& table) {
  LAMAS_CHECK(episode_over(), "an episode finished before it ended");
  EpisodeMetrics finished = position_.current;
  const AutomatonId start = table.automaton(game_->start_state(), 0);
  finished.start_entropy = start == kNoAutomaton ? 0.0 : table.entropy(start);
  finished.general_entropy = table.mean_entropy();
  K_ += config_->K_growth;
  ++position_.episode;
  position_.current = EpisodeMetrics{};
  position_.state = start_state();
  return finished;
}

void EpisodeDriver::restore(const EpisodePosition& position) {
  position_ = position;
  if (position_.state == kNoState) position_.state = start_state();
  K_ = KOfEpisode(*config_, position_.episode);
}

}  // namespace lamas
