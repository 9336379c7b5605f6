#include "common/experiments/reproduce/presentation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/automata/entropy.hpp"

namespace lamas {
namespace {

std::string Percent(int k, int n) { return Fixed(100.0 * k / n, 1); }

}  // namespace

std::string GameLabel(const std::string& game) { return game == "gg1" ? "GG1" : game == "gg2" ? "GG2" : game; }

std::string AxisLabel(Metric metric) {
  switch (metric) {
    case Metric::kReward1: return "Reward of agent 1";
    case Metric::kCollisions: return "Number of collisions";
    case Metric::kStartEntropy: return "Entropy of agent 1 in state (0 2)";
    case Metric::kGeneralEntropy: return "General entropy";
    case Metric::kNashRate: return "Fraction of runs on a Nash path";
    default: return "Steps";
  }
}

MetricRange PossibleRange(Metric metric, const MarkovGame& game, int max_steps) {
  const double steps = max_steps;
  int most_actions = 1;
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (!game.is_terminal(s)) most_actions = std::max(most_actions, game.num_actions(s, 0));
  }
  switch (metric) {
    case Metric::kReward1: {
      const RewardBounds r = game.reward_bounds(0);
      return {steps * std::min(r.min, 0.0), std::max(r.max, 0.0)};
    }
    case Metric::kCollisions: return {0.0, steps};
    case Metric::kStartEntropy: return {0.0, MaxEntropyBits(game.num_actions(game.start_state(), 0))};
    case Metric::kGeneralEntropy: return {0.0, MaxEntropyBits(most_actions)};
    case Metric::kNashRate: return {0.0, 1.0};
    default: return {0.0, steps};
  }
}

std::string ColumnPrefix(const std::string& label, Metric metric) {
  std::string prefix = label + " " + MetricName(metric);
  std::replace(prefix.begin(), prefix.end(), ',', ';');
  return prefix;
}

FigureSpec MakeFigureSpec(const FigureData& figure, bool lrep) {
  const Experiment& e = *figure.experiment;
  FigureSpec spec;
  spec.figure = FigureOf(e, figure.game->name());
  char file[64];
  std::snprintf(file, sizeof file, "fig%02d%s_%s.png", std::stoi(spec.figure), lrep ? "_lrep" : "",
                figure.game->name().c_str());
  spec.file = file;
  spec.title = "Fig. " + spec.figure + " (" + GameLabel(figure.game->name()) + "), Exp. " +
               std::to_string(e.number) + ": " + e.purpose + (lrep ? " - L_R-eP, b = a/10 (beyond the paper)" : "");
  const int max_steps = figure.series.front().series.spec.config.max_steps;
  spec.y_label = AxisLabel(e.metrics.front());
  spec.y_range = PossibleRange(e.metrics.front(), *figure.game, max_steps);
  if (e.metrics.size() > 1) {
    spec.y2_label = AxisLabel(e.metrics[1]);
    spec.y2_range = PossibleRange(e.metrics[1], *figure.game, max_steps);
  }
  return spec;
}

std::string TableCsvName(const TableData& table) {
  return "table" + std::to_string(table.table->number) + "_" + table.table->game + ".csv";
}

std::string TableCsv(const TableData& table, const Results& results) {
  std::string text =
      "pairing,extra,trials,nash_paths,percent,wilson_low,wilson_high,paper_percent,hu_wellman_percent,"
      "lrep_percent,locked_runs\n";
  for (const TableRowData& r : table.rows) {
    const CurveResult& c = results.curve(r.key);
    const int n = static_cast<int>(c.runs.size());
    const MeanCi w = WilsonInterval(c.nash_paths(), n);
    text += r.row->label + "," + (r.row->extra ? "yes" : "no") + "," + std::to_string(n) + "," +
            std::to_string(c.nash_paths()) + "," + Percent(c.nash_paths(), n) + "," + Fixed(100 * w.lo) + "," +
            Fixed(100 * w.hi) + "," + (r.row->paper < 0 ? "" : Fixed(r.row->paper, 0)) + "," +
            (r.row->hw < 0 ? "" : Fixed(r.row->hw, 0)) + ",";
    if (!r.lrep_key.empty()) {
      const CurveResult& l = results.curve(r.lrep_key);
      text += Percent(l.nash_paths(), static_cast<int>(l.runs.size()));
    }
    text.append(",").append(std::to_string(c.locked_runs())).append("\n");
  }
  return text;
}

std::vector<SpeedRow> SpeedRows(const Results& results) {
  std::vector<SpeedRow> rows;
  std::vector<std::string> seen;
  auto add = [&](const FigureData& f, const std::string& suffix) {
    for (const PlottedSeries& s : f.series) {
      if (std::find(seen.begin(), seen.end(), s.key) != seen.end()) continue;
      seen.push_back(s.key);
      const CurveResult& c = results.curve(s.key);
      rows.push_back({f.game->name(), "Exp " + std::to_string(f.experiment->number) + ": " + s.series.label + suffix,
                      &c, SpeedOf(c)});
    }
  };
  for (const FigureData& f : results.figures) add(f, "");
  for (const FigureData& f : results.lrep_ablation) add(f, ", L_R-eP");
  std::stable_sort(rows.begin(), rows.end(), [](const SpeedRow& a, const SpeedRow& b) { return a.game < b.game; });
  return rows;
}

std::string SpeedCsv(const Results& results) {
  std::string text = "game,curve,runs,reached,never,median,p10,p90\n";
  for (const SpeedRow& r : SpeedRows(results)) {
    std::string label = r.label;
    std::replace(label.begin(), label.end(), ',', ';');
    text += r.game + "," + label + "," + std::to_string(r.speed.runs) + "," + std::to_string(r.speed.reached) + "," +
            std::to_string(r.speed.runs - r.speed.reached) + ",";
    if (r.speed.reached > 0) text += Fixed(r.speed.median, 1) + "," + Fixed(r.speed.p10, 1) + "," + Fixed(r.speed.p90, 1);
    else text += ",,";
    text += "\n";
  }
  return text;
}

}  // namespace lamas
