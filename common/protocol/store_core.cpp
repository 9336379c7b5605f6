#include "common/protocol/store_core.hpp"

#include <algorithm>
#include <cmath>

#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {

const std::vector<CounterField>& CounterFields() {
  using C = StoreCounters;
  static const std::vector<CounterField> fields = {
      {"batches", &C::batches, false},
      {"applied", &C::applied, false},
      {"unknown_automaton", &C::unknown_automaton, true},
      {"action_out_of_range", &C::action_out_of_range, true},
      {"non_finite_beta", &C::non_finite_beta, true},
      {"beta_out_of_range", &C::beta_out_of_range, true},
      {"wrong_run", &C::wrong_run, true},
      {"wrong_game", &C::wrong_game, true},
      {"malformed_batch", &C::malformed_batch, true},
      {"empty_batch", &C::empty_batch, true},
      {"oversized_batch", &C::oversized_batch, true},
      {"wrong_partition", &C::wrong_partition, true},
      {"not_owned", &C::not_owned, true},
      {"duplicates", &C::duplicates, false},
      {"conflicts", &C::conflicts, false},
      {"own_dummy_updates", &C::own_dummy_updates, false},
      {"walker_waits", &C::walker_waits, false},
      {"walker_wait_timeouts", &C::walker_wait_timeouts, false},
  };
  return fields;
}

namespace {

// StoreStats carries these two as fixed fields; the others go in its list.
bool FixedInStats(const CounterField& f) { return f.member == &StoreCounters::batches || f.member == &StoreCounters::applied; }

}  // namespace

proto::StoreCounters CountersToProto(const StoreCounters& c) {
  proto::StoreCounters out;
  for (const CounterField& f : CounterFields()) (*out.mutable_values())[f.name] = c.*f.member;
  return out;
}

StoreCounters CountersFromProto(const proto::StoreCounters& c) {
  StoreCounters out;
  for (const CounterField& f : CounterFields()) {
    const auto it = c.values().find(f.name);
    if (it != c.values().end()) out.*f.member = it->second;
  }
  return out;
}

StoreCounters CountersFromStats(const wire::StoreStats& s) {
  StoreCounters out;
  out.batches = s.batches();
  out.applied = s.applied();
  for (const wire::StoreCounter& counter : s.counters()) {
    for (const CounterField& f : CounterFields()) {
      if (counter.name() == f.name && !FixedInStats(f)) out.*f.member = counter.value();
    }
  }
  return out;
}

StoreCounters CountersOfPartitions(const std::map<std::uint32_t, wire::StoreStats>& by_partition) {
  StoreCounters sum;
  for (const auto& [partition, stats] : by_partition) {
    const StoreCounters c = CountersFromStats(stats);
    for (const CounterField& f : CounterFields()) sum.*f.member += c.*f.member;
  }
  return sum;
}

std::uint64_t StoreCounters::rejected() const {
  std::uint64_t total = 0;
  for (const CounterField& f : CounterFields()) total += f.rejection ? this->*f.member : 0;
  return total;
}

std::vector<std::pair<const char*, std::uint64_t>> RejectedByKind(const wire::StoreStats& s) {
  const StoreCounters counters = CountersFromStats(s);
  std::vector<std::pair<const char*, std::uint64_t>> out;
  for (const CounterField& f : CounterFields()) {
    if (f.rejection) out.emplace_back(f.name, counters.*f.member);
  }
  return out;
}

std::uint64_t RejectedTotal(const wire::StoreStats& stats) { return CountersFromStats(stats).rejected(); }

wire::StoreStats ToStoreStats(const RunSpec& spec, int partition, const StoreCounters& c, std::uint64_t version,
                              double updates_per_second) {
  wire::StoreStats out;
  out.run_id(spec.run_id);
  out.partition(static_cast<std::uint32_t>(partition));
  out.version(version);
  out.ready_version(version);
  out.batches(c.batches);
  out.applied(c.applied);
  for (const CounterField& f : CounterFields()) {
    if (FixedInStats(f)) continue;
    wire::StoreCounter counter;
    counter.name(f.name);
    counter.value(c.*f.member);
    out.counters().push_back(std::move(counter));
  }
  out.updates_per_second(updates_per_second);
  return out;
}

StoreSeat SeatOf(const RunSpec& spec, int partition) {
  return {partition, PartitionMap(spec).automata(partition)};
}

std::size_t BatchLimit(const RunSpec& spec) {
  return std::max<std::size_t>(4096, 4 * static_cast<std::size_t>(spec.total_automata));
}

bool AcceptBatchHeader(const RunSpec& spec, int partition, const wire::ReinforcementBatch& batch,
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
  if (batch.partition() != static_cast<std::uint32_t>(partition)) {
    ++counters.wrong_partition;
    return false;
  }
  return true;
}

bool AcceptReinforcement(const ProbabilityTable& table, AutomatonRange owned,
                         const ReinforcementFields& update, StoreCounters& counters) {
  if (update.automaton >= static_cast<std::uint32_t>(table.num_automata())) {
    ++counters.unknown_automaton;
    return false;
  }
  if (!owned.holds(update.automaton)) {
    ++counters.not_owned;
    return false;
  }
  if (update.action >= table.num_actions(static_cast<AutomatonId>(update.automaton))) {
    ++counters.action_out_of_range;
    return false;
  }
  if (!std::isfinite(update.beta)) {
    ++counters.non_finite_beta;
    return false;
  }
  if (update.beta < 0.0 || update.beta > 1.0) {
    ++counters.beta_out_of_range;
    return false;
  }
  return true;
}

std::uint64_t ApplyBatch(const RunSpec& spec, const StoreSeat& seat, const wire::ReinforcementBatch& batch,
                         ProbabilityTable& table, StoreCounters& counters,
                         std::vector<std::uint8_t>& changed) {
  if (!AcceptBatchHeader(spec, seat.partition, batch, counters)) return 0;
  const LinearScheme scheme = spec.params().scheme;
  std::uint64_t applied = 0;
  const std::vector<wire::Reinforcement>& updates = batch.reinforcements();
  // A large table's automata lie far apart in a batch (every walker's groups
  // interleave): a miss to memory per update, first on the automaton's
  // offset, then on its probabilities. Both are asked for ahead, the offset
  // twice as far, so that neither stalls the update loop.
  const std::span<const std::int32_t> offsets = table.offsets();
  const double* values = table.values().data();
  const auto automata = static_cast<std::uint32_t>(table.num_automata());
  constexpr std::size_t kValuesAhead = 8;
  constexpr std::size_t kOffsetsAhead = 2 * kValuesAhead;
  for (std::size_t k = 0; k < updates.size(); ++k) {
    if (k + kOffsetsAhead < updates.size()) {
      const std::uint32_t id = updates[k + kOffsetsAhead].automaton();
      if (id < automata) __builtin_prefetch(&offsets[id]);
    }
    if (k + kValuesAhead < updates.size()) {
      const std::uint32_t id = updates[k + kValuesAhead].automaton();
      if (id < automata) __builtin_prefetch(values + offsets[id], 1);
    }
    const ReinforcementFields update = ReinforcementFields::Of(updates[k]);
    if (!AcceptReinforcement(table, seat.owned, update, counters)) continue;
    table.update_lazy(static_cast<AutomatonId>(update.automaton), update.action, update.beta,
                      scheme);  // entropy computed when read
    changed[update.automaton / spec.shard_size] = 1;
    ++applied;
  }
  counters.applied += applied;
  return applied;
}

LockstepCollector::LockstepCollector(const RunSpec& spec, StoreSeat seat, DummyLayout& layout,
                                     const ProbabilityTable& table)
    : spec_(&spec),
      seat_(seat),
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
  if (seat_.owned.size() != static_cast<std::uint32_t>(table_->num_automata())) {
    std::erase_if(expected_, [&](AutomatonId id) { return !seat_.owned.holds(static_cast<std::uint32_t>(id)); });
  }
  held_expected_ = 0;
  for (AutomatonId id : expected_) {
    wanted_[id] = 1;
    held_expected_ += slot_[id] >= 0 ? 1 : 0;
  }
}

void LockstepCollector::hold(const ReinforcementFields& update, StoreCounters& counters) {
  const auto id = static_cast<AutomatonId>(update.automaton);
  if (const std::int32_t slot = slot_[id]; slot >= 0) {
    ++counters.duplicates;
    const Held& held = held_[slot];
    if (held.action != update.action || held.beta != update.beta) ++counters.conflicts;
    return;
  }
  slot_[id] = static_cast<std::int32_t>(held_.size());
  held_.push_back({id, update.action, update.beta});
  held_expected_ += wanted_[id];
}

void LockstepCollector::on_batch(const wire::ReinforcementBatch& batch, StoreCounters& counters) {
  if (!AcceptBatchHeader(*spec_, seat_.partition, batch, counters)) return;
  if (batch.step() > step_) {  // nobody can compute a step the store has not opened
    ++counters.malformed_batch;
    return;
  }
  // Every update is checked, also in a stale batch, so bad input is counted by
  // its kind whatever step it names.
  const bool stale = batch.step() < step_;
  for (const wire::Reinforcement& received : batch.reinforcements()) {
    const ReinforcementFields update = ReinforcementFields::Of(received);
    if (!AcceptReinforcement(*table_, seat_.owned, update, counters)) continue;
    if (stale) {
      ++counters.duplicates;
    } else {
      hold(update, counters);
    }
  }
}

std::size_t LockstepCollector::hold_computed(std::span<const PendingUpdate> updates) {
  std::size_t added = 0;
  for (const PendingUpdate& u : updates) {
    if (slot_[u.automaton] >= 0) continue;
    slot_[u.automaton] = static_cast<std::int32_t>(held_.size());
    held_.push_back({u.automaton, u.action, u.beta});
    held_expected_ += wanted_[u.automaton];
    ++added;
  }
  return added;
}

const std::vector<PendingUpdate>& LockstepCollector::held_updates() {
  ordered_.clear();
  if (!complete()) return ordered_;
  for (AutomatonId id : expected_) {
    const Held& held = held_[slot_[id]];
    ordered_.push_back({id, held.action, held.beta});
  }
  return ordered_;
}

void LockstepCollector::resume_at(std::uint64_t step) {
  reset();
  step_ = step;
}

bool LockstepCollector::try_apply(ProbabilityTable& table, StoreCounters& counters) {
  if (!complete()) return false;
  ApplyUpdates(held_updates(), spec_->params().scheme, table);
  counters.applied += ordered_.size();
  applied_.swap(ordered_);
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
