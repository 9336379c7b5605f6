// The dummy walker (machines.hpp): heartbeats so that the store assigns it
// dummy groups, and computes their updates.
//   lockstep  every acting assigned group of each Tick, as one batch, from the
//             table at exactly version `step` (design S5, S7: whoever computes
//             a group computes the same updates)
//   async     batches round robin over its groups as fast as it may (the pace
//             cap: sweeps_per_step sweeps per real step), from the newest table
#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include "common/algorithms/episode_driver.hpp"
#include "common/core/counter_rng.hpp"
#include "common/core/error.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/spec_gate.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {

class WalkerMachine::Impl {
 public:
  Impl(WalkerMachine& self, WalkerConfig config)
      : self_(self),
        config_(std::move(config)),
        gate_(config_.run_id, config_.expect_game_hash),
        async_base_(Mix64(std::hash<std::string>()(config_.id)) << 24) {}

  void on_input(Time now, const Input& input, Outbox& out) {
    now_ = now;
    if (finished_) return;
    if (!gate_.spec()) {
      if (!gate_.admit(input)) return;
      begin(now, out);
      gate_.replay([&](const Input& held) { on_input(now, held, out); });
      return;
    }
    if (const auto* shard = SampleOf<wire::AutomatonShard>(input)) {
      replica_->apply(*shard);
    } else if (const auto* tick = SampleOf<wire::Tick>(input)) {
      take_tick(*tick);
    } else if (const auto* assignment = SampleOf<wire::WalkerAssignment>(input)) {
      take_assignment(*assignment, out);
    } else if (const auto* report = SampleOf<wire::EpisodeReport>(input)) {
      finished_ = IsFinalReport(spec(), *report);
      return;
    }
    if (lockstep()) play_tick(now, out);
  }

  void on_timer(Time now, Outbox& out) {
    now_ = now;
    if (!replica_ || finished_) return;
    if (now >= next_beat_) heartbeat(now, out);
    if (lockstep()) {
      play_tick(now, out);
    } else if (may_play()) {
      play_async(out);
    }
  }

  Time next_timer() const {
    if (!replica_ || finished_) return kNever;
    if (!lockstep() && may_play()) return now_;
    Time next = next_beat_;
    if (lockstep() && !due_.empty()) next = std::min(next, waiting_since_ + kStallNotice);
    return next;
  }

  bool finished() const { return finished_; }
  const RunSpec* spec_or_null() const { return gate_.spec(); }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t sent_off_home() const {
    if (sent_to_.empty()) return 0;
    return sent_ - *std::max_element(sent_to_.begin(), sent_to_.end());
  }

 private:
  const RunSpec& spec() const { return *gate_.spec(); }
  bool lockstep() const { return spec().mode == RunMode::kLockstep; }

  void begin(Time now, Outbox& out) {
    replica_.emplace(spec());
    layout_.emplace(spec());
    params_.emplace(spec());
    map_.emplace(spec());
    sent_to_.assign(spec().partitions, 0);
    heartbeat(now, out);
  }

  void take_tick(const wire::Tick& tick) {
    if (tick.run_id() != spec().run_id) return;
    // A walker that joins mid-run paces itself from the step it joins at,
    // not from step 0 (a burst of catch-up sweeps would over-train its groups).
    if (!tick_) sweep_ = std::max<std::uint64_t>(sweep_, tick.step());
    // Lockstep: the referee announces step t + 1 before step t's table is
    // out, so a step still waiting for its table must not be replaced.
    if (lockstep()) due_[tick.step()] = tick;
    tick_ = tick;
  }

  void take_assignment(const wire::WalkerAssignment& a, Outbox& out) {
    if (a.walker() != config_.id || a.run_id() != spec().run_id || a.epoch() <= epoch_) return;
    epoch_ = a.epoch();
    assigned_.clear();
    for (std::int32_t state : a.dummy_states()) {
      if (state >= 0 && state < spec().game->num_states() && layout_->group_at(state) >= 0) {
        assigned_.push_back(layout_->group_at(state));
      }
    }
    // Played in the order of their states, as LaLearner plays anchored groups:
    // the table is then read (and the store's batches written) front to back,
    // not at random, which on a table larger than the caches was a miss to
    // memory per automaton (the groups' own order is the seed's placement).
    std::sort(assigned_.begin(), assigned_.end(),
              [&](int x, int y) { return layout_->position(x) < layout_->position(y); });
    self_.take_groups(groups_, assigned_);
    mine_flag_.assign(static_cast<std::size_t>(layout_->num_groups()), 0);
    for (int g : groups_) mine_flag_[static_cast<std::size_t>(g)] = 1;
    group_states_.clear();
    for (int g : groups_) group_states_.push_back(layout_->position(g));
    cursor_ = 0;
    // Lockstep: the current step is computed again for the new groups.
    if (tick_ && lockstep()) due_[tick_->step()] = *tick_;
    if (config_.verbose) out.log("epoch " + std::to_string(epoch_) + ", " + std::to_string(groups_.size()) + " group(s)");
  }

  void heartbeat(Time now, Outbox& out) {
    wire::WalkerHeartbeat beat;
    beat.walker(config_.id);
    beat.run_id(spec().run_id);
    beat.beat(beats_++);
    beat.assignment_epoch(epoch_);
    beat.reinforcements_sent(sent_);
    out.publish(std::move(beat));
    next_beat_ = now + config_.heartbeat;
  }

  // Lockstep: every acting assigned group of the next due Tick, as one batch.
  void play_tick(Time now, Outbox& out) {
    // Steps the table has passed were applied without this walker's help.
    while (!due_.empty() && replica_->complete() && due_.begin()->first < replica_->min_version()) {
      due_.erase(due_.begin());
    }
    if (due_.empty()) return;
    const wire::Tick tick = due_.begin()->second;
    if (!replica_->at_version(tick.step())) {
      if (waiting_for_ != tick.step()) {
        waiting_for_ = tick.step();
        waiting_since_ = now;
      }
      if (stall_.due(tick.step(), AsTimePoint(now))) {
        out.log("step " + std::to_string(tick.step()) + ": waiting for the store's table (replica " +
                replica_->describe() + ")");
      }
      return;
    }
    due_.erase(due_.begin());
    if (!tick.dummies_act() || groups_.empty()) return;
    mine_.clear();
    for (int g : layout_->acting(tick.old_state(), true)) {
      if (mine_flag_[static_cast<std::size_t>(g)] != 0) mine_.push_back(g);
    }
    updates_.clear();
    DummyUpdates(spec(), replica_->table(), *layout_, params_->at(tick.episode()), tick.step(),
                 mine_, updates_);
    send(tick.step(), out);
  }

  // Async: the next `batch` reinforcements, round robin over the groups; a
  // group on the real agents' latest state skips its turn (S6). A batch also
  // ends where the pace cap stops the walker, so nothing waits in it.
  void play_async(Outbox& out) {
    const StateId real_state = tick_ ? tick_->old_state() : kNoState;
    const LaParams& params = params_->at(tick_ ? tick_->episode() : 0);
    const auto per_group = static_cast<std::size_t>(spec().game->num_agents());
    const auto limit = static_cast<std::size_t>(config_.batch);
    updates_.clear();
    // Anchored groups stand on distinct states, so at most one group per sweep skips.
    for (std::size_t turn = 0; turn < 2 * groups_.size() + limit && updates_.size() + per_group <= limit; ++turn) {
      if (!may_play()) break;
      const int g = groups_[cursor_];
      const StateId at = group_states_[cursor_];
      if (++cursor_ == groups_.size()) {
        cursor_ = 0;
        ++sweep_;
      }
      if (at == real_state) continue;
      DummyUpdates(spec(), replica_->table(), *layout_, params, async_base_ + sweep_,
                   std::span<const int>(&g, 1), updates_);
    }
    if (!updates_.empty()) send(replica_->min_version(), out);
  }

  // A new sweep starts only within the pace cap.
  bool may_play() const {
    if (groups_.empty() || !replica_->complete()) return false;
    if (cursor_ != 0 || config_.sweeps_per_step <= 0) return true;
    const double steps = tick_ ? static_cast<double>(tick_->step() + 1) : 0.0;
    return static_cast<double>(sweep_) < config_.sweeps_per_step * steps;
  }

  // One batch per store partition the updates belong to.
  void send(std::uint64_t step, Outbox& out) {
    ForEachPartition(*map_, updates_, [&](int partition, auto first, auto end) {
      wire::ReinforcementBatch batch;
      batch.source(config_.id);
      batch.role(wire::SOURCE_ROLE_WALKER);
      batch.incarnation(config_.incarnation);
      batch.run_id(spec().run_id);
      batch.game_hash(spec().game_hash);
      batch.step(step);
      batch.batch(batches_++);
      batch.partition(static_cast<std::uint32_t>(partition));
      auto& updates = batch.reinforcements();
      updates.reserve(static_cast<std::size_t>(end - first));
      for (auto u = first; u != end; ++u) updates.push_back(ToWire(*u));
      const auto n = static_cast<std::uint64_t>(end - first);
      sent_ += n;
      sent_to_[partition] += n;
      out.publish(std::move(batch));
    });
  }

  WalkerMachine& self_;
  WalkerConfig config_;
  SpecGate gate_;
  std::uint64_t async_base_;
  std::optional<TableReplica> replica_;
  std::optional<DummyLayout> layout_;
  std::optional<EpisodeParams> params_;
  std::optional<PartitionMap> map_;
  std::vector<std::uint64_t> sent_to_;  // reinforcements sent, per store partition
  std::optional<wire::Tick> tick_;
  std::map<std::uint64_t, wire::Tick> due_;  // lockstep: announced steps not yet played
  std::uint64_t epoch_ = 0;
  std::vector<int> assigned_;
  std::vector<int> groups_;
  std::vector<StateId> group_states_;  // groups_[k]'s state (anchored: fixed), read in order
  // Per dummy group: in groups_ (a lookup per acting group, not a search).
  std::vector<std::uint8_t> mine_flag_;
  std::vector<int> mine_;
  std::vector<PendingUpdate> updates_;
  std::size_t cursor_ = 0;
  std::uint64_t sweep_ = 0;
  std::uint64_t beats_ = 0;
  std::uint64_t sent_ = 0;
  std::uint64_t batches_ = 0;
  Time now_{};
  Time next_beat_{};
  std::uint64_t waiting_for_ = ~0ull;
  Time waiting_since_{};
  StallNotice stall_;
  bool finished_ = false;
};

WalkerMachine::WalkerMachine(WalkerConfig config) : impl_(std::make_unique<Impl>(*this, std::move(config))) {}
WalkerMachine::~WalkerMachine() = default;
void WalkerMachine::start(Time, Outbox&) {}
void WalkerMachine::on_input(Time now, const Input& input, Outbox& out) {
  ForEachUnfolded(input, [&](const Input& in) { impl_->on_input(now, in, out); });
}
void WalkerMachine::on_timer(Time now, Outbox& out) { impl_->on_timer(now, out); }
Time WalkerMachine::next_timer() const { return impl_->next_timer(); }
bool WalkerMachine::finished() const { return impl_->finished(); }
const RunSpec* WalkerMachine::spec() const { return impl_->spec_or_null(); }
std::uint64_t WalkerMachine::reinforcements_sent() const { return impl_->sent(); }
std::uint64_t WalkerMachine::reinforcements_off_home() const { return impl_->sent_off_home(); }

void WalkerMachine::take_groups(std::vector<int>& held, const std::vector<int>& assigned) { held = assigned; }

}  // namespace lamas::protocol
