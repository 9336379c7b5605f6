#include "services/lamas/train_summary.hpp"

#include <cmath>
#include <sstream>

#include "common/core/number_text.hpp"
#include "common/experiments/reproduce/stats.hpp"

namespace lamas {
namespace {

constexpr std::size_t kLabelWidth = 13;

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

std::string SummaryLabel(const std::string& name) {
  return name.size() >= kLabelWidth ? name + " " : name + std::string(kLabelWidth - name.size(), ' ');
}

std::string SummaryHeadline(const TrainRequest& request, int runs) {
  const std::string settings = Settings(request.config);
  std::ostringstream text;
  text << request.game->name() << ", " << request.config.algorithm << ": " << runs << (runs == 1 ? " run x " : " runs x ")
       << request.config.episodes << " episodes, seed " << request.seed
       << (settings.empty() ? "" : " (" + settings + ")");
  return text.str();
}

std::string SummaryLearningLines(const TrainFigures& f) {
  std::ostringstream text;
  if (f.runs > 0) {
    const MeanCi nash = WilsonInterval(f.nash_runs, f.runs);
    text << SummaryLabel("Nash path") << f.nash_runs << " of " << f.runs << (f.runs == 1 ? " run (" : " runs (")
         << Percent(nash.mean) << ", 95% CI " << Percent(nash.lo) << "-" << Percent(nash.hi) << ")\n";
    if (f.to_nash.empty()) {
      text << SummaryLabel("to Nash") << "no run reached a Nash path and kept it\n";
    } else {
      text << SummaryLabel("to Nash") << "median " << RoundedText(f.median_to_nash, 4) << " episodes (p10-p90 "
           << RoundedText(f.p10_to_nash, 4) << "-" << RoundedText(f.p90_to_nash, 4) << ", " << f.to_nash.size()
           << (f.to_nash.size() == 1 ? " run)\n" : " runs)\n");
    }
    // A Nash policy's NashConv is 0 up to rounding in the best-response sums.
    const double nashconv = std::abs(f.mean_nashconv) < 1e-9 ? 0.0 : f.mean_nashconv;
    text << SummaryLabel("NashConv") << "mean " << RoundedText(nashconv, 4) << "\n";
  }
  return text.str();
}

std::string SummaryFigureLines(const SummaryFigures& s) {
  const TrainFigures& f = s.figures;
  std::ostringstream text;
  text << SummaryLearningLines(f);
  text << SummaryLabel("speed") << RoundedText(s.wall_seconds, 3) << " s, "
       << RoundedText(f.la_updates_per_second / 1e6, 3) << " M LA updates/s " << s.speed_context << "\n";
  text << SummaryLabel("memory") << "peak " << RoundedText(static_cast<double>(s.peak_rss_bytes) / 1e6, 3) << " MB"
       << (s.memory_context.empty() ? "" : " " + s.memory_context) << "\n";
  return text.str();
}

std::string HumanSummary(const TrainReport& report, const std::string& out) {
  const TrainRequest& request = report.request;
  SummaryFigures figures;
  figures.figures = ComputeFigures(report);
  figures.wall_seconds = report.wall_seconds;
  figures.speed_context = "on " + std::to_string(request.threads) + " threads" +
                          (request.threads_per_run > 1 ? " x " + std::to_string(request.threads_per_run) + " per run" : "");
  figures.peak_rss_bytes = report.peak_rss_bytes;
  std::ostringstream text;
  text << SummaryHeadline(request, figures.figures.runs) << "\n" << SummaryFigureLines(figures);
  text << SummaryLabel("outputs") << (out.empty() ? "none (no --out)" : out) << "\n";
  return text.str();
}

}  // namespace lamas
