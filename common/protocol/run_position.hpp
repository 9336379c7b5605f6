// File: run_position.hpp
// Where a lockstep run stands after the steps the store has applied (issue 5,
// "the run position it needs"): the next step's global counter, its episode,
// its step within the episode, the real agents' state, the metrics of the
// episode in progress and every finished episode's record. The store follows
// the referee's Ticks and Transitions as it applies them and writes this into
// its checkpoint; a restarted referee continues from it. The rules are
// Referee::play_episode's: an episode ends on a terminal state or after
// max_steps, the next one starts at EpisodeStart(spec, step), and the finished
// episode's entropies are read from the table as it is after its last step.
//
//   RunPosition position(spec);
//   position.on_applied(tick, transition, layout, table);  // after try_apply
//   position.fill(checkpoint);
#pragma once

#include <cstdint>
#include <vector>

#include "common/automata/probability_table.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/proto/checkpoint.pb.h"
#include "lamas_wire.h"

namespace lamas::protocol {

class RunPosition {
 public:
  explicit RunPosition(const RunSpec& spec);

  // Continues from a checkpoint's position and records.
  void restore(const proto::StoreCheckpoint& checkpoint);
  // Step `tick.step()` ended with `transition` and is applied to `table`.
  void on_applied(const wire::Tick& tick, const wire::Transition& transition, DummyLayout& layout,
                  const ProbabilityTable& table);
  // Async only: steps whose Tick or Transition never reached the store (a
  // store restarted mid-run, or one so far behind that the keep-last history
  // dropped them) cannot be followed; the position jumps to `tick` instead, and
  // an episode it jumps out of is not recorded. Returns the steps skipped.
  std::uint64_t skip_to(const wire::Tick& tick);
  // Writes step, episode, episode_step, old_state, k, current_episode and
  // episodes_in_log (the count of finished(); the records go to the episode log).
  void fill(proto::StoreCheckpoint& checkpoint) const;
  const std::vector<proto::EpisodeRecord>& finished() const { return finished_; }

  std::uint64_t step() const { return step_; }
  std::uint64_t episode() const { return episode_; }

 private:
  const RunSpec* spec_;
  std::uint64_t step_ = 0;
  std::uint64_t episode_ = 0;
  std::uint64_t episode_step_ = 0;
  StateId state_;
  proto::EpisodeRecord current_;
  std::vector<proto::EpisodeRecord> finished_;
};

}  // namespace lamas::protocol
