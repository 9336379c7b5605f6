// File: range_checks.hpp
// CLI11 checks whose refusal reads "must be >= 0, got -3": CLI11's own
// NonNegativeNumber and PositiveNumber print the limits of a double (a
// 309-digit number). Used by the `lamas` command (services/lamas/cli_words.hpp)
// and the role services' flags (common/net).
//
//   app.add_option("--walkers", walkers)->check(AtLeast(0));
//   app.add_option("--retick-ms", retick_ms)->check(Above(0));
#pragma once

#include <CLI/CLI.hpp>

namespace lamas {

CLI::Validator AtLeast(double min);              // "must be >= min"
CLI::Validator Above(double min);                // "must be > min"
CLI::Validator InRange(double min, double max);  // "must be in [min, max]"

}  // namespace lamas
