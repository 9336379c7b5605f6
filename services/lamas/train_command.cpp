// `lamas train`: R runs of one algorithm on one game, in process.
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "common/experiments/progress.hpp"
#include "common/experiments/train_outputs.hpp"
#include "services/lamas/commands.hpp"
#include "services/lamas/run_flags.hpp"
#include "services/lamas/train_summary.hpp"

namespace lamas {
namespace {

struct TrainOptions {
  RunFlags run;
  std::string out;
  bool json = false;
  bool quiet = false;
  bool no_track = false;
  bool full_policy = false;
};

// SIGINT and SIGTERM during the computation: the runs stop between episodes.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void OnStopSignal(int signal) {
  g_signal.store(signal);
  g_stop.store(true);
}

class StopSignals {
 public:
  StopSignals() {
    previous_int_ = std::signal(SIGINT, OnStopSignal);
    previous_term_ = std::signal(SIGTERM, OnStopSignal);
  }
  ~StopSignals() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

void RunTrain(const TrainOptions& options) {
  TrainRequest request = ToTrainRequest(options.run);
  for (const std::string& warning : IgnoredFlagWarnings(options.run, request.config)) {
    std::cerr << "lamas train: warning: " << warning << "\n";
  }
  if (!options.out.empty()) ProveWritable(options.out);  // before any compute
  request.track_nash = !options.no_track;
  request.progress = !options.quiet && ProgressBar::StderrIsTerminal();
  request.stop = &g_stop;
  TrainReport report;
  {
    const StopSignals signals;
    report = RunTraining(request);
  }
  const bool interrupted = g_stop.load();
  const bool written = !options.out.empty() && !report.runs.empty();
  if (written) WriteTrainOutputs(options.out, report, "", options.full_policy);
  if (interrupted) {
    const int signal = g_signal.load();
    std::cerr << "lamas train: interrupted by " << (signal == SIGINT ? "SIGINT" : "SIGTERM") << "; ";
    if (report.runs.empty()) {
      std::cerr << "no run had finished, nothing written\n";
    } else {
      std::cerr << "the " << report.runs.size() << " finished runs (0-" << report.runs.size() - 1 << " of "
                << request.runs << ")" << (written ? " are written to " + options.out : " are not written (no --out)")
                << "\n";
    }
    throw Interrupted{signal};
  }
  if (options.json) {
    std::cout << SummaryJson(report) << std::endl;
  } else if (!options.quiet) {
    std::cout << HumanSummary(report, options.out);
  }
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* train = app.add_subcommand("train", "train R independent runs in process");
  AddRunFlags(*train, options->run, /*with_runs=*/true);
  train->add_option("--out", options->out, "write episodes.csv, summary.json, policy.txt/.tsv here");
  train->add_flag("--json", options->json, "print the summary as one JSON object on stdout");
  train->add_flag("--full", options->full_policy, "policy.txt draws every state's board, not only the first 64");
  train->add_flag("--quiet", options->quiet, "no progress bar or messages");
  train->add_flag("--no-track-nash", options->no_track,
                  "skip judging the greedy policy after every episode (faster for big games)");
  train->callback([options] { RunTrain(*options); });
}

}  // namespace lamas
