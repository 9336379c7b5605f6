#include "common/protocol/run_position.hpp"

#include <algorithm>

#include "common/core/error.hpp"

namespace lamas::protocol {

proto::EpisodeRecord ToRecord(const EpisodeMetrics& m, int num_agents) {
  proto::EpisodeRecord record;
  record.set_steps(static_cast<std::uint32_t>(m.steps));
  for (int i = 0; i < num_agents; ++i) record.add_reward(m.reward[i]);
  record.set_collisions(static_cast<std::uint32_t>(m.collisions));
  record.set_start_entropy(m.start_entropy);
  record.set_general_entropy(m.general_entropy);
  record.set_la_updates(m.la_updates);
  return record;
}

EpisodeMetrics FromRecord(const proto::EpisodeRecord& r, int num_agents) {
  EpisodeMetrics m;
  m.steps = static_cast<int>(r.steps());
  for (int i = 0; i < r.reward_size() && i < num_agents; ++i) m.reward[i] = r.reward(i);
  m.collisions = static_cast<int>(r.collisions());
  m.start_entropy = r.start_entropy();
  m.general_entropy = r.general_entropy();
  m.la_updates = r.la_updates();
  return m;
}

EpisodePosition PositionOf(const proto::StoreCheckpoint& c, int num_agents) {
  EpisodePosition p;
  p.step = c.step();
  p.episode = static_cast<int>(c.episode());
  p.current = FromRecord(c.current_episode(), num_agents);
  p.current.steps = static_cast<int>(c.episode_step());
  p.state = c.old_state() >= 0 ? c.old_state() : kNoState;
  return p;
}

std::string MissingRunPosition(const proto::StoreCheckpoint& checkpoint, const RunSpec& spec) {
  if (spec.partitions > 1 && checkpoint.old_state() < 0 &&
      checkpoint.episode() < static_cast<std::uint64_t>(spec.config.episodes)) {
    return "it holds no run position (written by a store partition that did not follow it)";
  }
  return "";
}

std::int64_t StepUpdates(const RunSpec& spec, DummyLayout& layout, const wire::Tick& tick) {
  const auto n = static_cast<std::int64_t>(spec.game->num_agents());
  return n * static_cast<std::int64_t>(1 + layout.acting(tick.old_state(), tick.dummies_act()).size());
}

wire::Tick PendingTick(std::uint64_t run_id, const proto::PendingStep& p) {
  wire::Tick tick;
  tick.run_id(run_id);
  tick.step(p.step());
  tick.episode(p.episode());
  tick.episode_step(p.episode_step());
  tick.old_state(p.old_state());
  tick.dummies_act(p.dummies_act());
  return tick;
}

void KeepTransition(const wire::Transition& t, proto::PendingStep& p) {
  proto::KeptTransition& kept = *p.mutable_transition();
  kept.set_new_state(t.new_state());
  for (std::uint8_t a : t.joint_action()) kept.add_joint_action(a);
  for (double r : t.rewards()) kept.add_rewards(r);
  kept.set_goal_mask(t.goal_mask());
  kept.set_terminal(t.terminal());
  kept.set_collision(t.collision());
}

wire::Transition PendingTransition(std::uint64_t run_id, const proto::PendingStep& p) {
  const proto::KeptTransition& kept = p.transition();
  wire::Transition t;
  t.run_id(run_id);
  t.episode(p.episode());
  t.step(p.step());
  t.old_state(p.old_state());
  // An action past an octet is kept out of range rather than wrapped into it.
  for (std::uint32_t a : kept.joint_action()) t.joint_action().push_back(static_cast<std::uint8_t>(std::min(a, 255u)));
  for (double r : kept.rewards()) t.rewards().push_back(r);
  t.new_state(kept.new_state());
  t.goal_mask(kept.goal_mask());
  t.terminal(kept.terminal());
  t.collision(kept.collision());
  return t;
}

RunPosition::RunPosition(const RunSpec& spec)
    : spec_(&spec), rng_(spec.rng()), driver_(*spec.game, spec.config, rng_), from_reports_(spec.partitions > 1) {}

void RunPosition::restore(const proto::StoreCheckpoint& checkpoint, std::vector<proto::EpisodeRecord> finished) {
  driver_.restore(PositionOf(checkpoint, spec_->game->num_agents()));
  finished_ = std::move(finished);
  complete_ = finished_.size();
}

void RunPosition::take_report(const wire::EpisodeReport& report) {
  if (!from_reports_ || report.episode() < complete_) return;
  reports_[report.episode()] = {report.start_entropy(), report.general_entropy()};
  settle_reports();
}

void RunPosition::settle_reports() {
  for (auto it = reports_.begin(); it != reports_.end() && it->first == complete_ && complete_ < finished_.size();
       it = reports_.erase(it)) {
    finished_[complete_].set_start_entropy(it->second.first);
    finished_[complete_].set_general_entropy(it->second.second);
    ++complete_;
  }
}

void RunPosition::on_applied(const wire::Tick& tick, const wire::Transition& transition, DummyLayout& layout,
                             const ProbabilityTable& table) {
  ActorMove move = FromTransition(*spec_, transition);
  if (driver_.step() != tick.step()) skip_to(tick);
  driver_.record_step(move, StepUpdates(*spec_, layout, tick));
  if (!driver_.episode_over()) return;
  finished_.push_back(ToRecord(driver_.finish_episode(table), spec_->game->num_agents()));
  // Partitioned, the entropies just read are of this partition's part of
  // the table only: the referee's report replaces them.
  if (from_reports_) settle_reports();
}

std::uint64_t RunPosition::skip_to(const wire::Tick& tick) {
  LAMAS_CHECK(tick.step() >= driver_.step(), "a position only moves forward");
  const std::uint64_t skipped = tick.step() - driver_.step();
  EpisodePosition p;
  p.step = tick.step();
  p.episode = static_cast<int>(tick.episode());
  if (p.episode == driver_.episode()) p.current = driver_.current();
  p.current.steps = static_cast<int>(tick.episode_step());
  p.state = tick.old_state();
  driver_.restore(p);
  return skipped;
}

void RunPosition::fill(proto::StoreCheckpoint& checkpoint) const {
  checkpoint.set_step(driver_.step());
  checkpoint.set_episode(static_cast<std::uint64_t>(driver_.episode()));
  checkpoint.set_episode_step(static_cast<std::uint64_t>(driver_.episode_step()));
  // The run's last step leaves no next state to stand on.
  checkpoint.set_old_state(driver_.run_over() ? -1 : driver_.state());
  checkpoint.set_k(driver_.K());
  *checkpoint.mutable_current_episode() = ToRecord(driver_.current(), spec_->game->num_agents());
  // The records themselves go to the episode log (the store appends them).
  checkpoint.clear_episodes();
  checkpoint.set_episodes_in_log(complete());
}

}  // namespace lamas::protocol
