#include "services/lamas/reproduce_summary.hpp"

#include <filesystem>
#include <map>
#include <sstream>

#include "common/core/number_text.hpp"
#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/plan.hpp"
#include "common/experiments/reproduce/presentation.hpp"
#include "services/lamas/train_summary.hpp"

namespace lamas {
namespace {

// "Experiments 1-10 and Tables 1-2" / "Experiment 3" / "Table 1".
std::string WhatRan(const Results& results) {
  std::vector<int> experiments, tables;
  for (const FigureData& f : results.figures) {
    if (experiments.empty() || experiments.back() != f.experiment->number) experiments.push_back(f.experiment->number);
  }
  for (const TableData& t : results.tables) tables.push_back(t.table->number);
  const auto range = [](const std::vector<int>& v) {
    if (v.size() == 1) return std::to_string(v.front());
    return std::to_string(v.front()) + "-" + std::to_string(v.back());
  };
  std::string text;
  if (!experiments.empty()) text = (experiments.size() == 1 ? "Experiment " : "Experiments ") + range(experiments);
  if (!tables.empty()) text += (text.empty() ? "" : " and ") + std::string(tables.size() == 1 ? "Table " : "Tables ") + range(tables);
  return text;
}

// "GG1: HOLDS 2, PARTLY 7, DOES NOT HOLD 1; GG2: ..." (the report's words).
std::string Verdicts(const Results& results) {
  std::map<std::string, std::map<Verdict, int>> counts;
  for (const FigureData& f : results.figures) ++counts[f.game->name()][JudgeFigure(f, results).verdict];
  std::string text;
  for (const auto& [game, by] : counts) {
    std::string line;
    for (const auto& [verdict, n] : by) line += (line.empty() ? "" : ", ") + std::string(VerdictText(verdict)) + " " + std::to_string(n);
    text += (text.empty() ? "" : "; ") + GameLabel(game) + ": " + line;
  }
  return text;
}

TrainFigures FiguresOf(const CurveResult& curve) {
  TrainFigures f;
  f.runs = static_cast<int>(curve.runs.size());
  f.nash_runs = curve.nash_paths();
  double nashconv = 0.0;
  for (const RunRecord& r : curve.runs) {
    nashconv += r.nash_conv;
    if (r.episodes_to_nash >= 0) f.to_nash.push_back(r.episodes_to_nash);
  }
  f.mean_nashconv = f.runs > 0 ? nashconv / f.runs : 0.0;
  const Speed speed = SpeedOf(curve);
  f.median_to_nash = speed.median;
  f.p10_to_nash = speed.p10;
  f.p90_to_nash = speed.p90;
  return f;
}

}  // namespace

std::string ReproduceHumanSummary(const Results& results, const std::string& out, std::int64_t peak_rss_bytes) {
  const Scale& scale = results.scale;
  std::ostringstream text;
  text << WhatRan(results) << ", " << scale.name << " scale: " << scale.online_runs << " runs x " << scale.online_episodes
       << " episodes per curve, " << scale.offline_trials << " offline trials x " << scale.offline_episodes
       << " episodes per table row, seed " << results.seed << "\n";
  if (!results.figures.empty()) text << SummaryLabel("verdicts") << Verdicts(results) << " (report.md says why)\n";
  for (const char* game : {"gg1", "gg2"}) {
    const auto it = results.curves.find(SpecKey(game, LearnerSpec{"proposed", "", PaperProposedConfig(scale)}));
    if (it == results.curves.end()) continue;
    text << GameLabel(game) << ", the paper's setting (proposed, a 0.05, b 0, K 1, maximum dummies):\n";
    text << SummaryLearningLines(FiguresOf(it->second));
  }
  text << SummaryLabel("speed") << RoundedText(results.wall_seconds, 3) << " s wall, "
       << RoundedText(results.cpu_seconds, 3) << " CPU s on " << results.threads << " threads ("
       << results.curves.size() << " distinct curves)\n";
  text << SummaryLabel("memory") << "peak " << RoundedText(static_cast<double>(peak_rss_bytes) / 1e6, 3) << " MB\n";
  int pngs = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(out, error)) pngs += entry.path().extension() == ".png";
  text << SummaryLabel("outputs") << out << " (report.md, summary.json, the CSVs, " << pngs << " figures)\n";
  return text.str();
}

}  // namespace lamas
