#include "common/protocol/store_core.hpp"

#include <algorithm>
#include <cmath>

#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {

proto::StoreCounters CountersToProto(const StoreCounters& c) {
  proto::StoreCounters out;
  out.set_batches(c.batches);
  out.set_applied(c.applied);
  out.set_unknown_automaton(c.unknown_automaton);
  out.set_action_out_of_range(c.action_out_of_range);
  out.set_non_finite_beta(c.non_finite_beta);
  out.set_beta_out_of_range(c.beta_out_of_range);
  out.set_wrong_run(c.wrong_run);
  out.set_wrong_game(c.wrong_game);
  out.set_malformed_batch(c.malformed_batch);
  out.set_empty_batch(c.empty_batch);
  out.set_oversized_batch(c.oversized_batch);
  out.set_duplicates(c.duplicates);
  out.set_conflicts(c.conflicts);
  return out;
}

StoreCounters CountersFromProto(const proto::StoreCounters& c) {
  StoreCounters out;
  out.batches = c.batches();
  out.applied = c.applied();
  out.unknown_automaton = c.unknown_automaton();
  out.action_out_of_range = c.action_out_of_range();
  out.non_finite_beta = c.non_finite_beta();
  out.beta_out_of_range = c.beta_out_of_range();
  out.wrong_run = c.wrong_run();
  out.wrong_game = c.wrong_game();
  out.malformed_batch = c.malformed_batch();
  out.empty_batch = c.empty_batch();
  out.oversized_batch = c.oversized_batch();
  out.duplicates = c.duplicates();
  out.conflicts = c.conflicts();
  return out;
}

std::uint64_t StoreCounters::rejected() const {
  return unknown_automaton + action_out_of_range + non_finite_beta + beta_out_of_range +
         wrong_run + wrong_game + malformed_batch + empty_batch + oversized_batch;
}

std::vector<std::pair<const char*, std::uint64_t>> RejectedByKind(const wire::StoreStats& s) {
  return {{"unknown_automaton", s.rejected_unknown_automaton()},
          {"action_out_of_range", s.rejected_action_out_of_range()},
          {"non_finite_beta", s.rejected_non_finite_beta()},
          {"beta_out_of_range", s.rejected_beta_out_of_range()},
          {"wrong_run", s.rejected_wrong_run()},
          {"wrong_game", s.rejected_wrong_game()},
          {"malformed_batch", s.rejected_malformed_batch()},
          {"empty_batch", s.rejected_empty_batch()},
          {"oversized_batch", s.rejected_oversized_batch()}};
}

std::uint64_t RejectedTotal(const wire::StoreStats& stats) {
  std::uint64_t total = 0;
  for (const auto& [kind, count] : RejectedByKind(stats)) total += count;
  return total;
}

wire::StoreStats ToStoreStats(const RunSpec& spec, const StoreCounters& c, std::uint64_t version,
                              double updates_per_second) {
  wire::StoreStats out;
  out.run_id(spec.run_id);
  out.version(version);
  out.batches(c.batches);
  out.applied(c.applied);
  out.rejected_unknown_automaton(c.unknown_automaton);
  out.rejected_action_out_of_range(c.action_out_of_range);
  out.rejected_non_finite_beta(c.non_finite_beta);
  out.rejected_beta_out_of_range(c.beta_out_of_range);
  out.rejected_wrong_run(c.wrong_run);
  out.rejected_wrong_game(c.wrong_game);
  out.rejected_malformed_batch(c.malformed_batch);
  out.rejected_empty_batch(c.empty_batch);
  out.rejected_oversized_batch(c.oversized_batch);
  out.updates_per_second(updates_per_second);
  return out;
}

std::size_t BatchLimit(const RunSpec& spec) {
  return std::max<std::size_t>(4096, 4 * static_cast<std::size_t>(spec.total_automata));
}

bool AcceptBatchHeader(const RunSpec& spec, const wire::ReinforcementBatch& batch,
                       StoreCounters& counters) {
  ++counters.batches;
  if (batch.run_id() != spec.run_id) {
    ++counters.wrong_run;
    return false;
  }
  if (batch.game_hash() != spec.game_hash) {
    ++counters.wrong_game;
    return false;
  }
  if (batch.reinforcements().empty()) {
    ++counters.empty_batch;
    return false;
  }
  if (batch.reinforcements().size() > BatchLimit(spec)) {
    ++counters.oversized_batch;
    return false;
  }
  return true;
}

bool AcceptReinforcement(const ProbabilityTable& table, const wire::Reinforcement& update,
                         StoreCounters& counters) {
  if (update.automaton() >= static_cast<std::uint32_t>(table.num_automata())) {
    ++counters.unknown_automaton;
    return false;
  }
  if (update.action() >= table.num_actions(static_cast<AutomatonId>(update.automaton()))) {
    ++counters.action_out_of_range;
    return false;
  }
  if (!std::isfinite(update.beta())) {
    ++counters.non_finite_beta;
    return false;
  }
  if (update.beta() < 0.0 || update.beta() > 1.0) {
    ++counters.beta_out_of_range;
    return false;
  }
  return true;
}

std::uint64_t ApplyBatch(const RunSpec& spec, const wire::ReinforcementBatch& batch,
                         ProbabilityTable& table, StoreCounters& counters,
                         std::vector<std::uint8_t>& changed) {
  if (!AcceptBatchHeader(spec, batch, counters)) return 0;
  const LinearScheme scheme = spec.params().scheme;
  std::uint64_t applied = 0;
  for (const wire::Reinforcement& update : batch.reinforcements()) {
    if (!AcceptReinforcement(table, update, counters)) continue;
    const auto id = static_cast<AutomatonId>(update.automaton());
    table.update(id, update.action(), update.beta(), scheme);
    changed[update.automaton() / spec.shard_size] = 1;
    ++applied;
  }
  counters.applied += applied;
  return applied;
}

LockstepCollector::LockstepCollector(const RunSpec& spec, DummyLayout& layout,
                                     const ProbabilityTable& table)
    : spec_(&spec),
      layout_(&layout),
      table_(&table),
      slot_(table.num_automata(), -1),
      wanted_(table.num_automata(), 0) {}

void LockstepCollector::on_tick(const wire::Tick& tick) {
  if (tick.run_id() != spec_->run_id || tick.step() != step_) return;
  const MarkovGame& game = *spec_->game;
  if (tick.old_state() < 0 || tick.old_state() >= game.num_states() ||
      game.is_terminal(tick.old_state())) {
    return;
  }
  for (AutomatonId id : expected_) wanted_[id] = 0;
  tick_ = tick;
  ExpectedUpdates(*table_, tick.old_state(), layout_->acting(tick.old_state(), tick.dummies_act()),
                  *layout_, expected_);
  held_expected_ = 0;
  for (AutomatonId id : expected_) {
    wanted_[id] = 1;
    held_expected_ += slot_[id] >= 0 ? 1 : 0;
  }
}

void LockstepCollector::hold(const wire::Reinforcement& update, StoreCounters& counters) {
  const auto id = static_cast<AutomatonId>(update.automaton());
  if (const std::int32_t slot = slot_[id]; slot >= 0) {
    ++counters.duplicates;
    const Held& held = held_[slot];
    if (held.action != update.action() || held.beta != update.beta()) ++counters.conflicts;
    return;
  }
  slot_[id] = static_cast<std::int32_t>(held_.size());
  held_.push_back({id, update.action(), update.beta()});
  held_expected_ += wanted_[id];
}

void LockstepCollector::on_batch(const wire::ReinforcementBatch& batch, StoreCounters& counters) {
  if (!AcceptBatchHeader(*spec_, batch, counters)) return;
  if (batch.step() > step_) {  // nobody can compute a step the store has not opened
    ++counters.malformed_batch;
    return;
  }
  // Every update is checked, also in a stale batch, so bad input is counted by
  // its kind whatever step it names.
  const bool stale = batch.step() < step_;
  for (const wire::Reinforcement& update : batch.reinforcements()) {
    if (!AcceptReinforcement(*table_, update, counters)) continue;
    if (stale) {
      ++counters.duplicates;
    } else {
      hold(update, counters);
    }
  }
}

void LockstepCollector::resume_at(std::uint64_t step) {
  reset();
  step_ = step;
}

bool LockstepCollector::try_apply(ProbabilityTable& table, StoreCounters& counters) {
  if (!tick_ || held_expected_ < expected_.size()) return false;
  ordered_.clear();
  for (AutomatonId id : expected_) {
    const Held& held = held_[slot_[id]];
    ordered_.push_back({id, held.action, held.beta});
  }
  ApplyUpdates(ordered_, spec_->params().scheme, table);
  counters.applied += ordered_.size();
  ++step_;
  reset();
  return true;
}

void LockstepCollector::reset() {
  for (const Held& held : held_) slot_[held.automaton] = -1;
  for (AutomatonId id : expected_) wanted_[id] = 0;
  held_.clear();
  expected_.clear();
  held_expected_ = 0;
  tick_.reset();
}

}  // namespace lamas::protocol
