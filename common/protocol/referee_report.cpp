#include "common/protocol/referee_report.hpp"

#include <algorithm>

#include "common/algorithms/la_learner.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/resource_usage.hpp"
#include "common/protocol/store_core.hpp"

namespace lamas::protocol {

int EpisodesToNash(const std::vector<std::uint8_t>& nash_after_episode) {
  int kept_from = -1;
  for (int e = static_cast<int>(nash_after_episode.size()) - 1; e >= 0 && nash_after_episode[e]; --e) {
    kept_from = e;
  }
  return kept_from < 0 ? -1 : kept_from + 1;
}

RunOutcome FinishOutcome(const MarkovGame& game, std::vector<EpisodeMetrics> episodes,
                         std::vector<std::uint8_t> nash_after_episode,
                         const ProbabilityTable& table) {
  RunOutcome outcome;
  for (const EpisodeMetrics& m : episodes) outcome.la_updates += m.la_updates;
  outcome.episodes = std::move(episodes);
  outcome.nash_after_episode = std::move(nash_after_episode);
  outcome.final_policy = GreedyPolicy(game, table);
  JudgeFinalPolicy(game, outcome);
  if (!outcome.nash_after_episode.empty()) {
    outcome.episodes_to_nash = EpisodesToNash(outcome.nash_after_episode);
  }
  outcome.table_sha256 = table.sha256();
  return outcome;
}

TrainReport MakeTrainReport(const RunSpec& spec, RunOutcome outcome, double wall_seconds,
                            bool track_nash) {
  TrainReport report;
  report.request.game = spec.game;
  report.request.config = spec.config;
  report.request.seed = spec.seed;
  report.request.runs = 1;
  report.request.threads = 1;
  report.request.track_nash = track_nash;
  report.runs.push_back(std::move(outcome));
  report.wall_seconds = wall_seconds;
  report.peak_rss_bytes = PeakRssBytes();
  return report;
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

namespace {

std::string Stigmergy(const RunSpec& spec, const NetFigures& f) {
  if (spec.dummy_groups == 0) return "off (no dummy states in this algorithm)";
  if (f.entropy_only_steps == 0) return "on";
  if (f.entropy_only_steps >= f.steps) return "off: no walkers, entropy only";
  return "partial: " + std::to_string(f.entropy_only_steps) + " steps entropy only (no walkers)";
}

}  // namespace

std::string NetFiguresJson(const RunSpec& spec, const NetFigures& f) {
  const StoreCounters counters = CountersOfPartitions(f.stores);
  const std::uint64_t rejected = counters.rejected();
  const auto count = [](std::uint64_t v) { return static_cast<std::int64_t>(v); };
  JsonWriter json;
  json.begin_object()
      .field("mode", ModeName(spec.mode))
      .field("run", f.run_name)
      .field("run_id", std::to_string(spec.run_id))
      .field("game_hash", spec.game_hash)
      .field("protocol_version", static_cast<int>(wire::WIRE_PROTOCOL_VERSION))
      .field("dummy_groups", spec.dummy_groups)
      .field("store_partitions", spec.partitions)
      .field("walkers_expected", f.wait_walkers)
      .field("walkers_max", f.walkers_max)
      .field("walkers_distinct", f.walkers_distinct)
      .field("stigmergy", Stigmergy(spec, f))
      .field("entropy_only_steps", count(f.entropy_only_steps))
      .field("steps", count(f.steps))
      .field("steps_per_second", f.loop_seconds > 0 ? static_cast<double>(f.steps) / f.loop_seconds : 0.0, kMeasuredDigits)
      .field("agent_round_trip_us_p50", Percentile(f.round_trip_us, 0.5), kMeasuredDigits)
      .field("agent_round_trip_us_p99", Percentile(f.round_trip_us, 0.99), kMeasuredDigits)
      .field("step_us_p50", Percentile(f.step_us, 0.5), kMeasuredDigits)
      .field("step_us_p99", Percentile(f.step_us, 0.99), kMeasuredDigits)
      .field("store_rejected", count(rejected));
  for (const CounterField& c : CounterFields()) json.field("store_" + std::string(c.name), count(counters.*c.member));
  json
      .field("store_updates_per_second_mean",
             f.loop_seconds > 0 ? static_cast<double>(counters.applied) / f.loop_seconds : 0.0, kMeasuredDigits)
      .field("store_updates_per_second_peak", f.store_peak_updates_per_second, kMeasuredDigits)
      .field("resumed_at_step", f.resumed_at_step)
      .field("resumed_episodes_replayed", f.resumed_episodes_replayed)
      .field("agent_waits", f.agent_waits)
      .end_object();
  return "\"dds\":" + json.str();
}

}  // namespace lamas::protocol
