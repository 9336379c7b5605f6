// File: train_summary.hpp
// The short human summary `lamas train` prints on stdout when --json is not
// given: what ran, the Nash-path rate with its 95% Wilson interval, episodes to
// Nash (median, p10-p90), mean NashConv, speed, peak memory, where the outputs are.
//
//   gg1, proposed: 20 runs x 1000 episodes, seed 1 (a 0.05, b 0, K 1, dummies 55)
//   Nash path    18 of 20 runs (90%, 95% CI 70-97%)
//   ...
#pragma once

#include <string>

#include "common/experiments/train_runner.hpp"

namespace lamas {

// `out`: the output directory ("" when none was written).
std::string HumanSummary(const TrainReport& report, const std::string& out);

}  // namespace lamas
