// File: referee_report.hpp
// What the referee turns a networked run into: the TrainReport of `lamas train
// --runs 1` (train_runner.hpp; the same summary keys, table_sha256 included)
// and the DDS figures appended to the summary as one "dds" object.
//
//   RunOutcome outcome = FinishOutcome(*spec.game, episodes, nash, replica.table());
//   TrainReport report = MakeTrainReport(spec, std::move(outcome), wall_seconds, track_nash);
//   WriteTrainOutputs(out, report, NetFiguresJson(figures));
#pragma once

#include <map>

#include <cstdint>
#include <string>
#include <vector>

#include "common/automata/probability_table.hpp"
#include "common/experiments/train_runner.hpp"
#include "common/protocol/run_spec.hpp"
#include "lamas_wire.h"

namespace lamas::protocol {

struct NetFigures {
  std::string run_name;           // the run's name on the domain ("" in the simulator)
  int wait_walkers = 0;
  int walkers_max = 0;            // most walkers holding groups at once
  int walkers_distinct = 0;       // distinct walkers that held groups during the run
  std::uint64_t steps = 0;
  double loop_seconds = 0.0;      // from step 0's Tick to the final table
  std::uint64_t entropy_only_steps = 0;  // steps whose dummies did not act (no walkers)
  std::vector<double> round_trip_us;     // Tick written -> every agent's action in
  std::vector<double> step_us;           // lockstep: Tick written -> table at t + 1
  std::map<std::uint32_t, wire::StoreStats> stores;  // each store partition's last StoreStats
  double store_peak_updates_per_second = 0.0;        // the busiest partition's peak
  std::int64_t resumed_at_step = -1;     // a restarted referee: the step it resumed at
  bool resumed_episodes_replayed = false;  // the episodes before it replayed to judge their Nash path
  std::int64_t agent_waits = 0;          // times an agent was reported missing
};

// The engine's episodes_to_nash (train_runner.cpp): episodes after which the
// greedy policy follows a Nash path until the end; -1 if it never settles.
int EpisodesToNash(const std::vector<std::uint8_t>& nash_after_episode);

RunOutcome FinishOutcome(const MarkovGame& game, std::vector<EpisodeMetrics> episodes,
                         std::vector<std::uint8_t> nash_after_episode,
                         const ProbabilityTable& table);

TrainReport MakeTrainReport(const RunSpec& spec, RunOutcome outcome, double wall_seconds,
                            bool track_nash);

// `"dds":{...}`, ready for SummaryJson's extra_json.
std::string NetFiguresJson(const RunSpec& spec, const NetFigures& figures);

double Percentile(std::vector<double> values, double q);

}  // namespace lamas::protocol
