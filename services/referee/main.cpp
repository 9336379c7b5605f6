// lamas-referee: owns the game and the run of a networked lamas run
// (common/net/referee.hpp); takes the same run flags as `lamas train`.
#include "common/experiments/progress.hpp"
#include "common/net/referee.hpp"
#include "services/lamas/run_flags.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lamas-referee: plays the episodes of a networked lamas run and writes its outputs"};
  lamas::RunFlags run;
  std::string mode = "lockstep";
  bool quiet = false;
  lamas::net::RefereeOptions options;
  lamas::AddRunFlags(app, run, /*with_runs=*/false);
  app.add_option("--mode", mode, "lockstep (bit-identical to lamas train) | async")->capture_default_str();
  app.add_flag("--quiet", quiet, "no progress bar");
  lamas::net::AddRefereeFlags(app, options);
  return lamas::net::ServiceMain("lamas-referee", app, argc, argv, [&](lamas::net::StopSource& stop) {
    const lamas::TrainRequest request = lamas::ToTrainRequest(run);
    options.game = request.game;
    options.config = request.config;
    options.seed = request.seed;
    options.mode = lamas::protocol::ParseMode(mode, "--mode");
    options.progress = !quiet && lamas::ProgressBar::StderrIsTerminal();
    return lamas::net::Referee(options, stop).run();
  });
}
