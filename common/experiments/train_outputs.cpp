#include "common/experiments/train_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/policy_io.hpp"

namespace lamas {
namespace {

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(position);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (position - static_cast<double>(low)) * (values[high] - values[low]);
}

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw UsageError("cannot write " + path.string());
}

}  // namespace

TrainFigures ComputeFigures(const TrainReport& report) {
  TrainFigures f;
  f.runs = static_cast<int>(report.runs.size());
  double nash_conv_sum = 0.0;
  for (const RunOutcome& run : report.runs) {
    f.nash_runs += run.nash_path ? 1 : 0;
    nash_conv_sum += run.nash_conv;
    f.la_updates += run.la_updates;
    if (run.episodes_to_nash >= 0) f.to_nash.push_back(run.episodes_to_nash);
  }
  if (f.runs > 0) f.mean_nashconv = nash_conv_sum / f.runs;
  if (!f.to_nash.empty()) {
    double sum = 0.0;
    for (double v : f.to_nash) sum += v;
    f.mean_to_nash = sum / static_cast<double>(f.to_nash.size());
    f.median_to_nash = Quantile(f.to_nash, 0.5);
    f.p10_to_nash = Quantile(f.to_nash, 0.1);
    f.p90_to_nash = Quantile(f.to_nash, 0.9);
  }
  f.la_updates_per_second = report.wall_seconds > 0 ? f.la_updates / report.wall_seconds : 0.0;
  return f;
}

std::string ConfigJson(const RunConfig& config) {
  JsonWriter json;
  json.begin_object();
  for (const ConfigField& field : ConfigFields()) {
    const std::string key(field.name);
    const std::string text = field.get(config);
    const bool number = field.kind == FieldKind::kInt || field.kind == FieldKind::kDouble;
    if (number && text != "max") {
      json.raw_field(key, text);
    } else if (field.kind == FieldKind::kSwitch) {
      json.field(key, text == "true");
    } else {
      json.field(key, text);
    }
  }
  json.end_object();
  return json.str();
}

void ProveWritable(const std::string& dir, const std::string& flag) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError(flag + " " + dir + ": cannot create the directory: " + error.message());
  const std::filesystem::path probe = std::filesystem::path(dir) / ".lamas-write-test";
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    out << "lamas\n";
    out.flush();
    if (!out) throw UsageError(flag + " " + dir + ": the directory is not writable");
  }
  std::filesystem::remove(probe, error);
}

constexpr int kMeasured = kMeasuredDigits;

std::string SummaryJson(const TrainReport& report, const std::string& extra_json) {
  const TrainRequest& request = report.request;
  const TrainFigures f = ComputeFigures(report);
  const double runs = f.runs > 0 ? static_cast<double>(f.runs) : 1.0;
  JsonWriter json;
  json.begin_object()
      .field("game", request.game->name())
      .field("runs", f.runs)
      .raw_field("seed", std::to_string(request.seed))
      .field("threads", request.threads)
      .field("threads_per_run", request.threads_per_run)
      .raw_field("config", ConfigJson(request.config));
  if (report.interrupted) json.field("interrupted", true).field("runs_requested", request.runs);
  json.field("nash_path_rate", f.nash_runs / runs, kMeasured)
      .field("runs_on_nash_path", f.nash_runs)
      .field("mean_nashconv", f.mean_nashconv, kMeasured);
  if (f.to_nash.empty()) {
    json.null_field("mean_episodes_to_nash");
  } else {
    json.field("mean_episodes_to_nash", f.mean_to_nash, kMeasured)
        .field("median_episodes_to_nash", f.median_to_nash, kMeasured)
        .field("p10_episodes_to_nash", f.p10_to_nash, kMeasured)
        .field("p90_episodes_to_nash", f.p90_to_nash, kMeasured);
  }
  json.field("runs_reaching_nash", static_cast<int>(f.to_nash.size()))
      .field("la_updates", f.la_updates)
      .field("la_updates_per_second", f.la_updates_per_second, kMeasured)
      .field("peak_rss_bytes", report.peak_rss_bytes)
      .field("wall_seconds", report.wall_seconds, kMeasured)
      .field("table_sha256", report.runs.empty() ? std::string() : report.runs[0].table_sha256);
  std::string text = json.str();
  if (!extra_json.empty()) text += "," + extra_json;
  return text + "}";
}

std::string EpisodesCsv(const TrainReport& report) {
  const int n = report.request.game->num_agents();
  std::ostringstream out;
  out << "run,episode,steps";
  for (int i = 0; i < n; ++i) out << ",reward_" << i + 1;
  out << ",collisions,start_entropy,general_entropy,la_updates,nash_path\n";
  // Ten significant digits (%.10g), by to_chars: printf's are a third of
  // writing the outputs of a 20-run GG1 job.
  const auto number = [](double x) { return GeneralText(x, 10); };
  for (std::size_t r = 0; r < report.runs.size(); ++r) {
    const RunOutcome& run = report.runs[r];
    for (std::size_t e = 0; e < run.episodes.size(); ++e) {
      const EpisodeMetrics& m = run.episodes[e];
      out << r << ',' << e + 1 << ',' << m.steps;
      for (int i = 0; i < n; ++i) out << ',' << number(m.reward[i]);
      out << ',' << m.collisions << ',' << number(m.start_entropy) << ','
          << number(m.general_entropy) << ',' << m.la_updates << ',';
      if (e < run.nash_after_episode.size()) out << int{run.nash_after_episode[e]};
      out << '\n';
    }
  }
  return out.str();
}

void WriteTrainOutputs(const std::string& dir, const TrainReport& report, const std::string& extra_json,
                       bool full_policy) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("cannot create --out directory " + dir + ": " + error.message());
  const std::filesystem::path base(dir);
  const MarkovGame& game = *report.request.game;
  const JointPolicy& policy = report.runs.at(0).final_policy;
  WriteFile(base / "episodes.csv", EpisodesCsv(report));
  WriteFile(base / "summary.json", IndentJson(SummaryJson(report, extra_json)) + "\n");
  WriteFile(base / "policy.tsv", PolicyToTsv(game, policy));
  WriteFile(base / "policy.txt", "Greedy joint policy of run 0 on " + game.name() + "\n\n" +
                                     RenderPolicy(game, policy) + RenderPolicyLegend(game) + "\nEvery state:\n\n" +
                                     PolicyBoards(game, policy, full_policy ? SIZE_MAX : kPolicyBoards));
}

}  // namespace lamas
