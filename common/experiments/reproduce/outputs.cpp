#include "common/experiments/reproduce/outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/presentation.hpp"

namespace lamas {
namespace {

void CurveJson(JsonWriter& json, const std::string& key, const CurveResult& c) {
  const MeanCi late = MeanWithCi(c.late_rewards());
  const Speed speed = SpeedOf(c);
  int cycles = 0;
  for (const RunRecord& r : c.runs) cycles += r.cycles ? 1 : 0;
  json.begin_object()
      .field("key", key)
      .field("runs", static_cast<int>(c.runs.size()))
      .field("late_reward_mean", late.mean, kMeasuredDigits)
      .field("late_reward_ci_low", late.lo, kMeasuredDigits)
      .field("late_reward_ci_high", late.hi, kMeasuredDigits)
      .field("mean_reward", MeanWithCi(c.mean_rewards()).mean, kMeasuredDigits)
      .field("mean_collisions", MeanWithCi(c.mean_collisions()).mean, kMeasuredDigits)
      .field("nash_paths", c.nash_paths())
      .field("cycling_runs", cycles)
      .field("locked_runs", c.locked_runs())
      .field("runs_reaching_nash", speed.reached);
  if (speed.reached > 0) {
    json.field("median_episodes_to_nash", speed.median, kMeasuredDigits)
        .field("p10_episodes_to_nash", speed.p10, kMeasuredDigits)
        .field("p90_episodes_to_nash", speed.p90, kMeasuredDigits);
  }
  json.field("run_seconds", c.run_seconds, kMeasuredDigits).end_object();
}

void FigureJson(JsonWriter& json, const FigureData& figure, const Results& results, bool lrep) {
  const FigureSpec spec = MakeFigureSpec(figure, lrep);
  json.begin_object()
      .field("experiment", figure.experiment->number)
      .field("figure", spec.figure)
      .field("game", figure.game->name())
      .field("file", spec.file)
      .field("csv", FigureCsvName(figure, lrep))
      .field("title", spec.title)
      .field("x_label", "Episode")
      .field("y_label", spec.y_label)
      .field("y2_label", spec.y2_label)
      .field("y_min", spec.y_range.lo)
      .field("y_max", spec.y_range.hi);
  if (!spec.y2_label.empty()) json.field("y2_min", spec.y2_range.lo).field("y2_max", spec.y2_range.hi);
  json.begin_array("series");
  for (const PlottedSeries& s : figure.series) {
    for (std::size_t m = 0; m < figure.experiment->metrics.size(); ++m) {
      json.begin_object()
          .field("label", s.series.label)
          .field("column", ColumnPrefix(s.series.label, figure.experiment->metrics[m]))
          .field("axis", static_cast<int>(m))
          .field("key", s.key)
          .end_object();
    }
  }
  json.end_array();
  const Judgement j = JudgeFigure(figure, results);
  json.field("verdict", VerdictText(j.verdict)).begin_array("checks");
  for (const ClaimCheck& c : j.checks) {
    json.begin_object().field("claim", c.statement).field("measured", c.measured).field("verdict", VerdictText(c.verdict)).end_object();
  }
  json.end_array().end_object();
}

void TableJson(JsonWriter& json, const TableData& table, const Results& results) {
  json.begin_object().field("table", table.table->number).field("game", table.table->game).begin_array("rows");
  for (const TableRowData& r : table.rows) {
    const CurveResult& c = results.curve(r.key);
    json.begin_object()
        .field("pairing", r.row->label)
        .field("extra", r.row->extra)
        .field("trials", static_cast<int>(c.runs.size()))
        .field("nash_paths", c.nash_paths())
        .field("percent", 100.0 * c.nash_paths() / c.runs.size(), kMeasuredDigits)
        .field("paper_percent", r.row->paper)
        .field("hu_wellman_percent", r.row->hw)
        .field("locked_runs", c.locked_runs());
    if (!r.lrep_key.empty()) {
      const CurveResult& l = results.curve(r.lrep_key);
      json.field("lrep_percent", 100.0 * l.nash_paths() / l.runs.size(), kMeasuredDigits).field("lrep_locked_runs", l.locked_runs());
    }
    json.end_object();
  }
  json.end_array().end_object();
}

}  // namespace

std::string FigureCsvName(const FigureData& figure, bool lrep) {
  char name[64];
  std::snprintf(name, sizeof name, "exp%02d%s_%s.csv", figure.experiment->number, lrep ? "_lrep" : "",
                figure.game->name().c_str());
  return name;
}

std::string FigureCsv(const FigureData& figure, const Results& results) {
  std::vector<const SeriesStats*> columns;
  std::string text = "episode";
  for (const PlottedSeries& s : figure.series) {
    for (Metric m : figure.experiment->metrics) {
      const std::string prefix = ColumnPrefix(s.series.label, m);
      text += "," + prefix + " mean," + prefix + " lo," + prefix + " hi";
      columns.push_back(&results.curve(s.key).of(m));
    }
  }
  text += "\n";
  const std::size_t episodes = columns.front()->mean.size();
  for (std::size_t e = 0; e < episodes; ++e) {
    text += std::to_string(e + 1);
    for (const SeriesStats* c : columns) {
      for (double v : {c->mean[e], c->lo[e], c->hi[e]}) text.append(",").append(ShortNumber(v));
    }
    text += "\n";
  }
  return text;
}

std::string ReproduceSummaryJson(const Results& results) {
  JsonWriter json;
  json.begin_object()
      .field("scale", results.scale.name)
      .field("online_runs", results.scale.online_runs)
      .field("online_episodes", results.scale.online_episodes)
      .field("offline_trials", results.scale.offline_trials)
      .field("offline_episodes", results.scale.offline_episodes)
      .field("seed", static_cast<std::int64_t>(results.seed))
      .field("threads", results.threads)
      .field("wall_seconds", results.wall_seconds, kMeasuredDigits)
      .field("cpu_seconds", results.cpu_seconds, kMeasuredDigits)
      .field("load_average_before", results.load_before, kMeasuredDigits)
      .field("load_average_after", results.load_after, kMeasuredDigits);
  json.begin_array("curves");
  for (const auto& [key, curve] : results.curves) CurveJson(json, key, curve);
  json.end_array().begin_array("figures");
  for (const FigureData& f : results.figures) FigureJson(json, f, results, false);
  for (const FigureData& f : results.lrep_ablation) FigureJson(json, f, results, true);
  json.end_array().begin_array("tables");
  for (const TableData& t : results.tables) TableJson(json, t, results);
  json.end_array().end_object();
  return IndentJson(json.str()) + "\n";
}

std::string ShortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

void WriteTextFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::path(dir) / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw UsageError("cannot write " + path.string());
}

void WriteOutputs(const std::string& dir, const Results& results) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("cannot create --out directory " + dir + ": " + error.message());
  for (const FigureData& f : results.figures) WriteTextFile(dir, FigureCsvName(f), FigureCsv(f, results));
  for (const FigureData& f : results.lrep_ablation) WriteTextFile(dir, FigureCsvName(f, true), FigureCsv(f, results));
  for (const TableData& t : results.tables) WriteTextFile(dir, TableCsvName(t), TableCsv(t, results));
  if (!results.figures.empty()) WriteTextFile(dir, "speed.csv", SpeedCsv(results));
  WriteTextFile(dir, "summary.json", ReproduceSummaryJson(results));
}

}  // namespace lamas
