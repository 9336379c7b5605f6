// `lamas reproduce`: the seed paper's whole evaluation in one command.
#include "services/lamas/reproduce_command.hpp"

#include <iostream>
#include <memory>

#include "common/experiments/progress.hpp"
#include "common/experiments/reproduce/reproduce.hpp"

namespace lamas {
namespace {

void RunReproduce(ReproduceRequest request) {
  request.progress = !request.quiet && ProgressBar::StderrIsTerminal();
  if (request.experiment == "scaling") {
    const ScalingResults results = ReproduceScaling(request);
    if (!request.quiet) {
      std::cerr << "done: " << results.cells.size() << " (game, learner) cells in " << results.wall_seconds
                << " s; report in " << request.out << "/report.md\n";
    }
    return;
  }
  const Results results = Reproduce(request);
  if (!request.quiet) {
    std::cerr << "done: " << results.curves.size() << " distinct curves in " << results.wall_seconds
              << " s; report in " << request.out << "/report.md\n";
  }
}

}  // namespace

void AddReproduceCommand(CLI::App& app) {
  auto request = std::make_shared<ReproduceRequest>();
  CLI::App* command = app.add_subcommand(
      "reproduce", "rerun the seed paper's section 7 (Figs. 8-18, Tables 1-2): CSVs, PNGs, report.md");
  command->add_option("--experiment", request->experiment, "1..10, table1, table2, all, or scaling (beyond the paper's grids)")
      ->capture_default_str();
  command->add_option("--scale", request->scale, "quick (minutes, for tests) or paper (200 runs per curve; scaling: 30 runs per cell)")
      ->capture_default_str();
  command->add_option("--out", request->out, "output directory")->required();
  command->add_option("--threads", request->threads, "worker threads (0: every core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--seed", request->seed, "randomness seed")->capture_default_str();
  command->add_flag("--quiet", request->quiet, "no progress bar or messages");
  command->callback([request] { RunReproduce(*request); });
}

}  // namespace lamas
