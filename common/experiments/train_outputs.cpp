#include "common/experiments/train_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/core/error.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/policy_io.hpp"

namespace lamas {
namespace {

const char* NormalizationName(Normalization n) {
  return n == Normalization::kImmediate ? "immediate" : "cumulative";
}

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

std::string SummaryJson(const TrainReport& report, const std::string& extra_json) {
  const TrainRequest& request = report.request;
  const RunConfig& config = request.config;
  int nash_runs = 0;
  double nash_conv_sum = 0.0;
  std::int64_t la_updates = 0;
  std::vector<double> to_nash;
  for (const RunOutcome& run : report.runs) {
    nash_runs += run.nash_path ? 1 : 0;
    nash_conv_sum += run.nash_conv;
    la_updates += run.la_updates;
    if (run.episodes_to_nash >= 0) to_nash.push_back(run.episodes_to_nash);
  }
  const double runs = static_cast<double>(report.runs.size());
  JsonWriter json;
  json.begin_object()
      .field("game", request.game->name())
      .field("algorithm", config.algorithm)
      .field("runs", static_cast<int>(report.runs.size()))
      .field("episodes", config.episodes)
      .field("seed", static_cast<std::int64_t>(request.seed))
      .field("threads", request.threads)
      .field("a", config.a)
      .field("b", config.b)
      .field("K", config.K)
      .field("K_growth", config.K_growth)
      .field("dummy_states", config.dummy_states)
      .field("dummy_mode", config.dummy_mode == DummyMode::kAnchored ? "anchored" : "walking")
      .field("reward_normalization", NormalizationName(config.normalization))
      .field("start", config.start == StartMode::kFixed ? "fixed" : "random")
      .field("max_steps", config.max_steps)
      .field("nash_path_rate", nash_runs / runs)
      .field("runs_on_nash_path", nash_runs)
      .field("mean_nashconv", nash_conv_sum / runs);
  if (to_nash.empty()) {
    json.null_field("mean_episodes_to_nash");
  } else {
    double sum = 0.0;
    for (double v : to_nash) sum += v;
    json.field("mean_episodes_to_nash", sum / static_cast<double>(to_nash.size()))
        .field("median_episodes_to_nash", Quantile(to_nash, 0.5))
        .field("p10_episodes_to_nash", Quantile(to_nash, 0.1))
        .field("p90_episodes_to_nash", Quantile(to_nash, 0.9));
  }
  json.field("runs_reaching_nash", static_cast<int>(to_nash.size()))
      .field("la_updates", la_updates)
      .field("la_updates_per_second", report.wall_seconds > 0 ? la_updates / report.wall_seconds : 0.0)
      .field("peak_rss_bytes", report.peak_rss_bytes)
      .field("wall_seconds", report.wall_seconds)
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
  out.precision(10);
  for (std::size_t r = 0; r < report.runs.size(); ++r) {
    const RunOutcome& run = report.runs[r];
    for (std::size_t e = 0; e < run.episodes.size(); ++e) {
      const EpisodeMetrics& m = run.episodes[e];
      out << r << ',' << e + 1 << ',' << m.steps;
      for (int i = 0; i < n; ++i) out << ',' << m.reward[i];
      out << ',' << m.collisions << ',' << m.start_entropy << ',' << m.general_entropy << ','
          << m.la_updates << ',';
      if (e < run.nash_after_episode.size()) out << int{run.nash_after_episode[e]};
      out << '\n';
    }
  }
  return out.str();
}

void WriteTrainOutputs(const std::string& dir, const TrainReport& report, const std::string& extra_json) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("cannot create --out directory " + dir + ": " + error.message());
  const std::filesystem::path base(dir);
  const MarkovGame& game = *report.request.game;
  const JointPolicy& policy = report.runs.at(0).final_policy;
  WriteFile(base / "episodes.csv", EpisodesCsv(report));
  WriteFile(base / "summary.json", SummaryJson(report, extra_json) + "\n");
  WriteFile(base / "policy.tsv", PolicyToTsv(game, policy));
  WriteFile(base / "policy.txt", "Greedy joint policy of run 0 on " + game.name() + "\n\n" +
                                     RenderPolicy(game, policy) + "\n\nEvery state:\n\n" +
                                     PolicyBoards(game, policy));
}

}  // namespace lamas
