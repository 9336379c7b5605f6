// File: launch_summary.hpp
// The human summary `lamas launch` prints on stdout at the end of a run when
// --json is not given: train's lines (train_summary.hpp), read back from the
// run's summary.json, plus the networked figures: steps per second, the real
// agents' round trip, the walkers that took part, the restarts, the table's
// hash and where the outputs are.
//
//   gg1, proposed: 1 run x 200 episodes, seed 1 (a 0.05, K 1, dummies 55)
//   Nash path    1 of 1 run (100%, 95% CI 20.7-100%)
//   ...
//   network      lockstep, 690 steps/s, agent round trip p50 1.1 ms (p99 2 ms)
//   walkers      2 took part (2 asked for); restarts: none
//   table        sha256 3f1c...
//   outputs      out/net (episodes.csv, summary.json, policy.txt, policy.tsv, logs/)
#pragma once

#include <map>
#include <string>

#include "common/experiments/train_runner.hpp"

namespace lamas {

struct LaunchSummaryInput {
  const TrainRequest* request = nullptr;  // the run flags as given
  int walkers_asked = 0;
  std::string summary_json;                // OUT/summary.json, "processes" included
  std::map<std::string, int> restarts;     // per role, those restarted
  std::string out;                         // "" when the outputs were not kept
};

// Throws UsageError when summary_json cannot be read.
std::string LaunchHumanSummary(const LaunchSummaryInput& input);

}  // namespace lamas
