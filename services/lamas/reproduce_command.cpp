// `lamas reproduce`: the seed paper's whole evaluation in one command.
#include "services/lamas/reproduce_command.hpp"

#include <iostream>
#include <memory>

#include "common/core/number_text.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/resource_usage.hpp"
#include "common/experiments/reproduce/reproduce.hpp"
#include "services/lamas/cli_words.hpp"
#include "services/lamas/reproduce_summary.hpp"
#include "services/lamas/run_flags.hpp"

namespace lamas {
namespace {

void RunReproduce(ReproduceRequest request, const std::string& seed) {
  request.seed = ParseSeed(seed);
  request.progress = !request.quiet && ProgressBar::StderrIsTerminal();
  if (request.experiment == "scaling") {
    const ScalingResults results = ReproduceScaling(request);
    if (!request.quiet) {
      std::cout << "done: " << results.cells.size() << " (game, learner) cells in "
                << RoundedText(results.wall_seconds, 3) << " s; report in " << request.out << "/report.md\n";
    }
    return;
  }
  const Results results = Reproduce(request);
  if (!request.quiet) std::cout << ReproduceHumanSummary(results, request.out, PeakRssBytes());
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
      ->check(AtLeast(0))
      ->capture_default_str();
  auto seed = std::make_shared<std::string>(std::to_string(request->seed));
  command->add_option("--seed", *seed, "randomness seed, 0 .. 2^64-1")->capture_default_str();
  command->add_flag("--quiet", request->quiet, "no progress bar or messages");
  command->callback([request, seed] { RunReproduce(*request, *seed); });
}

}  // namespace lamas
