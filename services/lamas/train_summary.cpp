#include "services/lamas/train_summary.hpp"

#include <sstream>

#include "common/core/number_text.hpp"
#include "common/experiments/reproduce/stats.hpp"
#include "common/experiments/train_outputs.hpp"

namespace lamas {
namespace {

std::string Percent(double fraction) { return RoundedText(100.0 * fraction, 3) + "%"; }

// The parameters that differ from RunConfig's defaults and that the algorithm reads.
std::string Settings(const RunConfig& config) {
  const RunConfig defaults;
  std::string text;
  for (const ConfigField& f : ConfigFields()) {
    if (f.name == "algorithm" || f.name == "episodes" || !f.used_by_algorithm(config.algorithm)) continue;
    if (f.get(config) == f.get(defaults) && f.name != "a" && f.name != "K" && f.name != "dummies") continue;
    text += (text.empty() ? "" : ", ") + std::string(f.name) + " " + f.get(config);
  }
  return text;
}

}  // namespace

std::string HumanSummary(const TrainReport& report, const std::string& out) {
  const TrainRequest& request = report.request;
  const TrainFigures f = ComputeFigures(report);
  std::ostringstream text;
  const std::string settings = Settings(request.config);
  text << request.game->name() << ", " << request.config.algorithm << ": " << f.runs << " runs x "
       << request.config.episodes << " episodes, seed " << request.seed
       << (settings.empty() ? "" : " (" + settings + ")") << "\n";
  if (f.runs > 0) {
    const MeanCi nash = WilsonInterval(f.nash_runs, f.runs);
    text << "Nash path    " << f.nash_runs << " of " << f.runs << " runs (" << Percent(nash.mean) << ", 95% CI "
         << Percent(nash.lo) << "-" << Percent(nash.hi) << ")\n";
    if (f.to_nash.empty()) {
      text << "to Nash      no run reached a Nash path and kept it\n";
    } else {
      text << "to Nash      median " << RoundedText(f.median_to_nash, 4) << " episodes (p10-p90 "
           << RoundedText(f.p10_to_nash, 4) << "-" << RoundedText(f.p90_to_nash, 4) << ", " << f.to_nash.size()
           << " runs)\n";
    }
    text << "NashConv     mean " << RoundedText(f.mean_nashconv, 4) << "\n";
  }
  text << "speed        " << RoundedText(report.wall_seconds, 3) << " s, "
       << RoundedText(f.la_updates_per_second / 1e6, 3) << " M LA updates/s on " << request.threads << " threads\n";
  text << "memory       peak " << RoundedText(static_cast<double>(report.peak_rss_bytes) / 1e6, 3) << " MB\n";
  text << "outputs      " << (out.empty() ? "none (no --out)" : out) << "\n";
  return text.str();
}

}  // namespace lamas
