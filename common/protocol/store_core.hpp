// File: store_core.hpp
// The automata store's logic without DDS (design S5 and section 4): the checks
// every reinforcement must pass before it touches the table, the counters of
// StoreStats, and the lockstep collector that holds step t's updates until all
// of them are in and then applies them in LaLearner::step's order with the
// same floating-point operations (ApplyUpdates), so a lockstep table is
// bit-identical to the in-process one.
//
// A lockstep step t expects n updates from the real agents (their automata in
// Tick.old_state) and n from every acting dummy group. Updates are
// deduplicated by automaton: within a step each automaton is updated at most
// once (S5), so "same automaton" means "same (step, actor, agent)", and a
// replacement walker's recomputation (S7) is a harmless duplicate.
//
//   LockstepCollector collector(spec, layout);
//   collector.on_tick(tick);
//   collector.on_batch(batch, counters);
//   if (collector.try_apply(table)) PublishShards(collector.step());
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "common/automata/probability_table.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/proto/checkpoint.pb.h"
#include "lamas_wire.h"

namespace lamas::protocol {

struct StoreCounters {
  std::uint64_t batches = 0;
  std::uint64_t applied = 0;
  std::uint64_t unknown_automaton = 0;
  std::uint64_t action_out_of_range = 0;
  std::uint64_t non_finite_beta = 0;
  std::uint64_t beta_out_of_range = 0;
  std::uint64_t wrong_run = 0;
  std::uint64_t wrong_game = 0;
  std::uint64_t malformed_batch = 0;   // lockstep: of a step not yet opened
  std::uint64_t empty_batch = 0;
  std::uint64_t oversized_batch = 0;   // more than BatchLimit(spec) reinforcements
  std::uint64_t wrong_partition = 0;   // a batch addressed to another store partition
  std::uint64_t not_owned = 0;         // an automaton another partition owns
  std::uint64_t duplicates = 0;  // lockstep: already held, or of a step already applied
  std::uint64_t conflicts = 0;   // a duplicate with different values (a bug somewhere)
  std::uint64_t own_dummy_updates = 0;  // lockstep: computed by the store (no walker live)
  std::uint64_t walker_waits = 0;  // async: agents' batches held for the walkers (max_walker_lag)
  std::uint64_t walker_wait_timeouts = 0;  // ... and let in after walker_lag_wait without them

  std::uint64_t rejected() const;
};

// The one declaration of StoreCounters' members: every converter below, the
// checkpoint, StoreStats, the summary and the monitor derive from it.
struct CounterField {
  const char* name;                   // the member's name; its key in proto and StoreStats
  std::uint64_t StoreCounters::*member;
  bool rejection;                     // an update or batch refused (design section 4)
};
// In declaration order.
const std::vector<CounterField>& CounterFields();

// The counters a checkpoint carries (every field, so a resumed store's
// StoreStats go on where they were). An unknown name in the proto is ignored
// (a newer store's counter), a missing one is 0.
proto::StoreCounters CountersToProto(const StoreCounters& counters);
StoreCounters CountersFromProto(const proto::StoreCounters& counters);
// Every counter of a StoreStats sample (batches and applied included).
StoreCounters CountersFromStats(const wire::StoreStats& stats);

// Every counter of the store partitions' last StoreStats, added up.
StoreCounters CountersOfPartitions(const std::map<std::uint32_t, wire::StoreStats>& by_partition);

// Rejections by kind, as (name, count) in CounterFields' order; and their sum.
std::vector<std::pair<const char*, std::uint64_t>> RejectedByKind(const wire::StoreStats& stats);
std::uint64_t RejectedTotal(const wire::StoreStats& stats);

wire::StoreStats ToStoreStats(const RunSpec& spec, int partition, const StoreCounters& counters,
                              std::uint64_t version, double updates_per_second);

// Which part of the table a store serves: partition `partition` of
// spec.partitions, owning the automata `owned` (the whole table for one store).
struct StoreSeat {
  int partition = 0;
  AutomatonRange owned;
};
StoreSeat SeatOf(const RunSpec& spec, int partition);

// The most reinforcements one batch may carry: a lockstep batch holds at most
// one per automaton, an async walker sends --batch (default kWalkerBatchSize,
// 3,875) at a time, so anything past max(4096, 4 * automata) is hostile or
// broken. It keeps one sample from monopolising the store.
std::size_t BatchLimit(const RunSpec& spec);

// False (and the matching counter incremented) when the batch is of another
// run, game or partition, empty, or larger than BatchLimit.
bool AcceptBatchHeader(const RunSpec& spec, int partition, const wire::ReinforcementBatch& batch,
                       StoreCounters& counters);
// One reinforcement's fields, read once: the generated type's accessors are
// out-of-line calls, and the checks and the update read each field several times.
struct ReinforcementFields {
  std::uint32_t automaton = 0;
  int action = 0;
  double beta = 0.0;
  static ReinforcementFields Of(const wire::Reinforcement& update) {
    return {update.automaton(), update.action(), update.beta()};
  }
};

// False (and the matching counter incremented) when the update must not be
// applied (malformed, or of an automaton outside `owned`).
bool AcceptReinforcement(const ProbabilityTable& table, AutomatonRange owned,
                         const ReinforcementFields& update, StoreCounters& counters);

// Async: checks and applies a whole batch in arrival order; marks the shards
// it changed in `changed` (one flag per shard). Returns the updates applied.
std::uint64_t ApplyBatch(const RunSpec& spec, const StoreSeat& seat, const wire::ReinforcementBatch& batch,
                         ProbabilityTable& table, StoreCounters& counters,
                         std::vector<std::uint8_t>& changed);

class LockstepCollector {
 public:
  // Collects the updates of the automata `seat` owns.
  LockstepCollector(const RunSpec& spec, StoreSeat seat, DummyLayout& layout, const ProbabilityTable& table);

  // The step being collected (= the steps applied so far).
  std::uint64_t step() const { return step_; }
  bool has_tick() const { return tick_.has_value(); }
  const wire::Tick* tick() const { return tick_ ? &*tick_ : nullptr; }
  // Every expected update of the current step is held (try_apply would apply).
  bool complete() const { return tick_ && held_expected_ >= expected_.size(); }
  // A store restarted from its checkpoint collects step `step` next, nothing held.
  void resume_at(std::uint64_t step);
  // The referee's Tick for the current step; a repeated Tick may switch
  // dummies_act off (no walkers left), which shrinks the expected set.
  void on_tick(const wire::Tick& tick);
  void on_batch(const wire::ReinforcementBatch& batch, StoreCounters& counters);
  // Updates the store computed itself for the current step (no walker holds
  // their groups): held like a batch's, except that an automaton already held
  // keeps its update. Returns how many were new.
  std::size_t hold_computed(std::span<const PendingUpdate> updates);
  std::size_t expected() const { return tick_ ? expected_.size() : 0; }
  std::size_t held_expected() const { return held_expected_; }
  // When complete(): the held updates of the current step, in apply order
  // (valid until the next call that changes the collector).
  const std::vector<PendingUpdate>& held_updates();
  // Applies and advances when every expected update is held.
  bool try_apply(ProbabilityTable& table, StoreCounters& counters);
  // The updates the last try_apply applied, in its order (each automaton once:
  // a step updates an automaton at most once, S5); until the next try_apply.
  const std::vector<PendingUpdate>& last_applied() const { return applied_; }

 private:
  struct Held {
    AutomatonId automaton;
    int action;
    double beta;
  };
  void hold(const ReinforcementFields& update, StoreCounters& counters);
  void reset();

  const RunSpec* spec_;
  StoreSeat seat_;
  DummyLayout* layout_;
  const ProbabilityTable* table_;
  std::uint64_t step_ = 0;
  std::optional<wire::Tick> tick_;
  std::vector<AutomatonId> expected_;
  std::vector<std::int32_t> slot_;      // per automaton: index into held_, or -1
  std::vector<std::uint8_t> wanted_;    // per automaton: in expected_
  std::size_t held_expected_ = 0;
  std::vector<Held> held_;
  std::vector<PendingUpdate> ordered_;
  std::vector<PendingUpdate> applied_;
};

}  // namespace lamas::protocol
