#include "common/protocol/run_position.hpp"

#include "common/core/error.hpp"

namespace lamas::protocol {
namespace {

proto::EpisodeRecord EmptyRecord(int num_agents) {
  proto::EpisodeRecord record;
  for (int i = 0; i < num_agents; ++i) record.add_reward(0.0);
  return record;
}

}  // namespace

RunPosition::RunPosition(const RunSpec& spec)
    : spec_(&spec), state_(EpisodeStart(spec, 0)), current_(EmptyRecord(spec.game->num_agents())) {}

void RunPosition::restore(const proto::StoreCheckpoint& checkpoint) {
  step_ = checkpoint.step();
  episode_ = checkpoint.episode();
  episode_step_ = checkpoint.episode_step();
  state_ = checkpoint.old_state() >= 0 ? checkpoint.old_state() : EpisodeStart(*spec_, step_);
  current_ = checkpoint.has_current_episode() ? checkpoint.current_episode()
                                              : EmptyRecord(spec_->game->num_agents());
  finished_.assign(checkpoint.episodes().begin(), checkpoint.episodes().end());
}

void RunPosition::on_applied(const wire::Tick& tick, const wire::Transition& transition,
                             DummyLayout& layout, const ProbabilityTable& table) {
  const int n = spec_->game->num_agents();
  current_.set_steps(current_.steps() + 1);
  for (int i = 0; i < n && i < static_cast<int>(transition.rewards().size()); ++i) {
    current_.set_reward(i, current_.reward(i) + transition.rewards()[i]);
  }
  current_.set_collisions(current_.collisions() + (transition.collision() ? 1 : 0));
  current_.set_la_updates(current_.la_updates() +
                          static_cast<std::int64_t>(n * (1 + layout.acting(tick.old_state(), tick.dummies_act()).size())));
  step_ = tick.step() + 1;
  const bool ends = transition.terminal() || tick.episode_step() + 1 >= static_cast<std::uint32_t>(spec_->config.max_steps);
  if (!ends) {
    episode_ = tick.episode();
    episode_step_ = tick.episode_step() + 1;
    state_ = transition.new_state();
    return;
  }
  const AutomatonId start = table.automaton(spec_->game->start_state(), 0);
  current_.set_start_entropy(start == kNoAutomaton ? 0.0 : table.entropy(start));
  current_.set_general_entropy(table.mean_entropy());
  finished_.push_back(current_);
  current_ = EmptyRecord(n);
  episode_ = tick.episode() + 1;
  episode_step_ = 0;
  state_ = EpisodeStart(*spec_, step_);
}

std::uint64_t RunPosition::skip_to(const wire::Tick& tick) {
  LAMAS_CHECK(tick.step() >= step_, "a position only moves forward");
  const std::uint64_t skipped = tick.step() - step_;
  if (tick.episode() != episode_) current_ = EmptyRecord(spec_->game->num_agents());
  step_ = tick.step();
  episode_ = tick.episode();
  episode_step_ = tick.episode_step();
  state_ = tick.old_state();
  return skipped;
}

void RunPosition::fill(proto::StoreCheckpoint& checkpoint) const {
  checkpoint.set_step(step_);
  checkpoint.set_episode(episode_);
  checkpoint.set_episode_step(episode_step_);
  // The run's last step leaves no next state to stand on.
  const bool over = episode_ >= static_cast<std::uint64_t>(spec_->config.episodes);
  checkpoint.set_old_state(over ? -1 : state_);
  KSchedule K(spec_->config.K, spec_->config.K_growth);
  checkpoint.set_k(K.at(episode_));
  *checkpoint.mutable_current_episode() = current_;
  // The records themselves go to the episode log (the store appends them).
  checkpoint.clear_episodes();
  checkpoint.set_episodes_in_log(finished_.size());
}

}  // namespace lamas::protocol
