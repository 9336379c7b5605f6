// File: run_position.hpp
// Where a networked run stands, as the automata store follows it (issue 5):
// the store applies the referee's steps and advances the same EpisodeDriver
// the referee and `lamas train` play with (common/algorithms/episode_driver.hpp),
// so its checkpoint holds exactly the position a restarted referee continues
// from: the next step's global counter, its episode and step within it, the
// real agents' state, the episode in progress and every finished episode.
//
// Over several store partitions (issue 14) partition 0 follows the position.
// Its table holds only its own automata, so the two table-wide figures of a
// finished episode (the start state's entropy and the general entropy) are
// the referee's, from its EpisodeReport (take_report): until that arrives the
// episode is finished but not complete, and only complete episodes go to the
// episode log.
//
//   RunPosition position(spec);
//   position.on_applied(tick, transition, layout, table);  // after a step is applied
//   position.fill(checkpoint);
//   position.take_report(report);  // partitioned: the referee's figures of an episode
#pragma once

#include <cstdint>
#include <string>
#include <map>
#include <utility>
#include <vector>

#include "common/algorithms/episode_driver.hpp"
#include "common/automata/probability_table.hpp"
#include "common/proto/checkpoint.pb.h"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/step_rules.hpp"
#include "lamas_wire.h"

namespace lamas::protocol {

proto::EpisodeRecord ToRecord(const EpisodeMetrics& metrics, int num_agents);
EpisodeMetrics FromRecord(const proto::EpisodeRecord& record, int num_agents);

// The driver position a checkpoint holds (its finished episodes aside).
EpisodePosition PositionOf(const proto::StoreCheckpoint& checkpoint, int num_agents);

// Why partition 0's checkpoint of a run over several store partitions holds
// no run position, or "" (also "" for the single store's). Before partition 0
// followed the position its file held none: old_state -1 with episodes left.
std::string MissingRunPosition(const proto::StoreCheckpoint& checkpoint, const RunSpec& spec);

// The updates a step counts (design S9): n for the real agents plus n per acting group.
std::int64_t StepUpdates(const RunSpec& spec, DummyLayout& layout, const wire::Tick& tick);

// Lockstep over several partitions, partition 0's pending step
// (checkpoint.proto): its Tick, and the Transition kept with it.
wire::Tick PendingTick(std::uint64_t run_id, const proto::PendingStep& pending);
void KeepTransition(const wire::Transition& transition, proto::PendingStep& pending);
wire::Transition PendingTransition(std::uint64_t run_id, const proto::PendingStep& pending);

class RunPosition {
 public:
  explicit RunPosition(const RunSpec& spec);

  // Continues from a checkpoint's position, with its finished episodes.
  void restore(const proto::StoreCheckpoint& checkpoint, std::vector<proto::EpisodeRecord> finished);
  // Step `tick.step()` ended with `transition` and is applied to `table`.
  void on_applied(const wire::Tick& tick, const wire::Transition& transition, DummyLayout& layout,
                  const ProbabilityTable& table);
  // Async only: steps whose Tick or Transition never reached the store (a
  // store restarted mid-run, or one so far behind that the keep-last history
  // dropped them) cannot be followed; the position jumps to `tick` instead, and
  // an episode it jumps out of is not recorded. Returns the steps skipped.
  std::uint64_t skip_to(const wire::Tick& tick);
  // Partitioned: the referee's report of a finished episode (or of one still
  // to finish: a restarted partition 0 may read it first) completes its record.
  void take_report(const wire::EpisodeReport& report);
  // Writes step, episode, episode_step, old_state, k, current_episode and
  // episodes_in_log (the count of complete(); the records go to the episode log).
  void fill(proto::StoreCheckpoint& checkpoint) const;
  // Every finished episode, in order; the first complete() of them are final
  // (all of them unless partitioned).
  const std::vector<proto::EpisodeRecord>& finished() const { return finished_; }
  std::size_t complete() const { return from_reports_ ? complete_ : finished_.size(); }
  bool all_complete() const { return complete() == finished_.size(); }

  std::uint64_t step() const { return driver_.step(); }
  std::uint64_t episode() const { return static_cast<std::uint64_t>(driver_.episode()); }

 private:
  const RunSpec* spec_;
  CounterRng rng_;
  EpisodeDriver driver_;
  std::vector<proto::EpisodeRecord> finished_;
  bool from_reports_;        // partitioned: entropies from the referee's reports
  std::size_t complete_ = 0;  // ... the finished episodes that have theirs
  // Reported (start entropy, general entropy) of episodes not yet complete.
  std::map<std::uint64_t, std::pair<double, double>> reports_;

  void settle_reports();
};

}  // namespace lamas::protocol
