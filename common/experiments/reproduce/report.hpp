// File: report.hpp
// DIR/report.md of `lamas reproduce`: for every experiment the paper's claim, our
// numbers and a verdict (claims.hpp); Tables 1-2 beside the seed paper's and Hu &
// Wellman 2003's numbers; the speed of reaching a Nash path; the learned joint
// policy of a typical run as ASCII boards; and, in a section labelled as beyond
// the paper, L_R-I lock-in and the L_R-eP comparison.
//
// Example:
//   std::string md = ReportMarkdown(results, /*figures_note=*/"");
#pragma once

#include <string>

#include "common/experiments/reproduce/executor.hpp"

namespace lamas {

// `figures_note` is empty when the PNGs were drawn, else why they are missing.
std::string ReportMarkdown(const Results& results, const std::string& figures_note);

}  // namespace lamas
