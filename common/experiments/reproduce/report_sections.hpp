// File: report_sections.hpp
// The longer sections of report.md (report.hpp): Tables 1-2 beside the published
// numbers, the speed of reaching a Nash path, typical learned policies, and the
// beyond-the-paper lock-in / L_R-eP section. Each appends markdown to `md` and
// writes nothing when the selection did not run what it needs.
#pragma once

#include <sstream>

#include "common/experiments/reproduce/executor.hpp"

namespace lamas {

void TablesSection(std::ostringstream& md, const Results& results);
void SpeedSection(std::ostringstream& md, const Results& results);
void PolicySection(std::ostringstream& md, const Results& results);
void BeyondSection(std::ostringstream& md, const Results& results);

}  // namespace lamas
