// File: cli_words.hpp
// What makes the `lamas` command line speak in words: range checks whose
// message is "must be >= 0, got -3" (common/cli/range_checks.hpp), the nearest
// known name for a typo ("did you mean --episodes?"), and the
// one-line form of CLI11's parse errors.
//
//   launch->add_option("--walkers", o->walkers)->check(AtLeast(0));
//   Nearest("--episdoes", {"--episodes", "--seed"}) == "--episodes"
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common/cli/range_checks.hpp"  // AtLeast, Above, InRange

namespace lamas {

// The candidate closest to `word` by edit distance, or "" when none is close
// (distance above a third of the word's length, at least 2).
std::string Nearest(const std::string& word, const std::vector<std::string>& candidates);

// The one line `lamas` prints for a CLI11 parse error of `app`: an unknown flag
// or argument with the nearest known flag of the subcommand it was given to, a
// failed check as "--flag must be ...", a flag given twice as "--flag given 2
// times; give it once".
std::string ParseErrorLine(const CLI::App& app, const CLI::ParseError& error);

}  // namespace lamas
