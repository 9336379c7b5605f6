#include "common/baselines/episode_runner.hpp"

#include "common/core/error.hpp"

namespace lamas {

EpisodeRunner::EpisodeRunner(GamePtr game, const RunConfig& config, std::uint64_t seed, int run)
    : game_(std::move(game)),
      max_steps_(config.max_steps),
      random_start_(config.start == StartMode::kRandom),
      rng_(seed, static_cast<std::uint64_t>(run)) {
  LAMAS_CHECK(game_ != nullptr, "no game");
  if (max_steps_ < 1) throw ParameterError("max_steps", "must be >= 1, got " + std::to_string(max_steps_));
  if (random_start_) {
    random_starts_ = game_->random_start_states();
    if (random_starts_.empty())
      throw UsageError("game " + game_->name() + " has no random start states");
  }
}

StateId EpisodeRunner::start_state() const {
  if (!random_start_) return game_->start_state();
  return random_starts_[rng_.below(random_starts_.size(), step_, Stream::kStartState, 0, 0)];
}

}  // namespace lamas
