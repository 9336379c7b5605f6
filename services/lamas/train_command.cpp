// `lamas train`: R runs of one algorithm on one game, in process.
#include <iostream>
#include <memory>

#include "common/experiments/progress.hpp"
#include "common/experiments/train_outputs.hpp"
#include "services/lamas/commands.hpp"
#include "services/lamas/run_flags.hpp"

namespace lamas {
namespace {

struct TrainOptions {
  RunFlags run;
  std::string out;
  bool json = false;
  bool quiet = false;
  bool no_track = false;
};

void RunTrain(const TrainOptions& options) {
  TrainRequest request = ToTrainRequest(options.run);
  request.track_nash = !options.no_track;
  request.progress = !options.quiet && ProgressBar::StderrIsTerminal();
  const TrainReport report = RunTraining(request);
  if (!options.out.empty()) WriteTrainOutputs(options.out, report);
  if (options.json) {
    std::cout << SummaryJson(report) << std::endl;
  } else if (!options.quiet) {
    std::cerr << "done: " << report.runs.size() << " runs in " << report.wall_seconds << " s";
    if (!options.out.empty()) std::cerr << "; outputs in " << options.out;
    std::cerr << "\n";
  }
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* train = app.add_subcommand("train", "train R independent runs in process");
  AddRunFlags(*train, options->run, /*with_runs=*/true);
  train->add_option("--out", options->out, "write episodes.csv, summary.json, policy.txt/.tsv here");
  train->add_flag("--json", options->json, "print the summary as one JSON object on stdout");
  train->add_flag("--quiet", options->quiet, "no progress bar or messages");
  train->add_flag("--no-track-nash", options->no_track,
                  "skip judging the greedy policy after every episode (faster for big games)");
  train->callback([options] { RunTrain(*options); });
}

}  // namespace lamas
