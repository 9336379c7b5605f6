// File: reproduce_summary.hpp
// The short human summary `lamas reproduce` prints on stdout (unless --quiet):
// what ran, the verdicts per game, the Nash-path rate with its 95% Wilson
// interval, episodes to Nash (median, p10-p90) and mean NashConv of the paper's
// proposed setting per game, speed, peak memory, where the outputs are. The
// learning lines are train's (train_summary.hpp).
//
//   Experiments 1-10 and Tables 1-2, quick scale: 10 runs x 1000 episodes per curve, ...
//   verdicts     GG1 2 hold, 7 partly, 1 does not hold; GG2 ...
//   GG1, the paper's setting (proposed, a 0.05, K 1, maximum dummies)
//   Nash path    8 of 10 runs (80%, 95% CI 49%-94.3%)
//   ...
#pragma once

#include <string>

#include "common/experiments/reproduce/executor.hpp"

namespace lamas {

std::string ReproduceHumanSummary(const Results& results, const std::string& out, std::int64_t peak_rss_bytes);

}  // namespace lamas
