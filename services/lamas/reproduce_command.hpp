// File: reproduce_command.hpp
// `lamas reproduce`: reruns the seed paper's section-7 evaluation (Experiments
// 1-10, Tables 1-2) and writes CSVs, PNG figures and report.md
// (common/experiments/reproduce/reproduce.hpp).
//
// Example:
//   lamas reproduce --experiment all --scale quick --out results/quick
#pragma once

#include <CLI/CLI.hpp>

namespace lamas {

void AddReproduceCommand(CLI::App& app);

}  // namespace lamas
