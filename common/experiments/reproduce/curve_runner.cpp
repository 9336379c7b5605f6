#include "common/experiments/reproduce/curve_runner.hpp"

#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "common/baselines/paired_learner.hpp"
#include "common/core/error.hpp"
#include "common/eval/evaluation.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/algorithms.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/reproduce/lock_in.hpp"
#include "common/experiments/reproduce/stats.hpp"
#include "common/experiments/resource_usage.hpp"

namespace lamas {
namespace {

// One run's per-episode values of every metric, and its scalars.
struct RunTrace {
  std::array<std::vector<double>, kNumMetrics> values;
  RunRecord record;
};

double MeanOver(const std::vector<double>& v, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < v.size(); ++i) sum += v[i];
  return v.size() > from ? sum / static_cast<double>(v.size() - from) : 0.0;
}

int EpisodesToNash(const std::vector<double>& nash_after_episode) {
  int kept_from = -1;
  for (int e = static_cast<int>(nash_after_episode.size()) - 1; e >= 0 && nash_after_episode[e] > 0.5;
       --e) {
    kept_from = e;
  }
  return kept_from < 0 ? -1 : kept_from + 1;
}

RunTrace TraceOne(const CurveJob& job, int run) {
  std::unique_ptr<Learner> learner = MakeSpecLearner(job.game, job.spec, job.seed, run);
  const int episodes = job.spec.config.episodes;
  RunTrace trace;
  NashPathJudge judge(*job.game);
  for (auto& v : trace.values) v.reserve(episodes);
  auto& values = trace.values;
  for (int e = 0; e < episodes; ++e) {
    const EpisodeMetrics m = learner->run_episode(e);
    values[static_cast<int>(Metric::kReward1)].push_back(m.reward[0]);
    values[static_cast<int>(Metric::kCollisions)].push_back(m.collisions);
    values[static_cast<int>(Metric::kStartEntropy)].push_back(m.start_entropy);
    values[static_cast<int>(Metric::kGeneralEntropy)].push_back(m.general_entropy);
    values[static_cast<int>(Metric::kSteps)].push_back(m.steps);
    if (job.track_nash) {
      values[static_cast<int>(Metric::kNashRate)].push_back(judge.follows_greedy(*learner) ? 1.0
                                                                                           : 0.0);
    }
  }
  RunRecord& r = trace.record;
  r.final_policy = learner->greedy_policy();
  r.nash_path = FollowsNashPath(*job.game, r.final_policy);
  r.nash_conv = JudgePolicy(*job.game, r.final_policy, job.game->start_state()).nash_conv;
  if (job.track_nash) r.episodes_to_nash = EpisodesToNash(values[static_cast<int>(Metric::kNashRate)]);
  const LockIn lock = DetectLockIn(*job.game, r.final_policy, AutomataOf(*learner));
  r.cycles = lock.cycles;
  r.locked = lock.locked;
  r.cycle = lock.cycle;
  const auto late_from = static_cast<std::size_t>(episodes - std::max(1, static_cast<int>(episodes * kLateFraction)));
  r.late_reward = MeanOver(values[static_cast<int>(Metric::kReward1)], late_from);
  r.mean_reward = MeanOver(values[static_cast<int>(Metric::kReward1)], 0);
  r.late_collisions = MeanOver(values[static_cast<int>(Metric::kCollisions)], late_from);
  r.mean_collisions = MeanOver(values[static_cast<int>(Metric::kCollisions)], 0);
  return trace;
}

SeriesStats Reduce(const std::vector<RunTrace>& traces, int metric) {
  SeriesStats stats;
  const std::size_t episodes = traces.front().values[metric].size();
  std::vector<double> column(traces.size());
  for (std::size_t e = 0; e < episodes; ++e) {
    for (std::size_t r = 0; r < traces.size(); ++r) column[r] = traces[r].values[metric][e];
    const MeanCi m = MeanWithCi(column);
    stats.mean.push_back(m.mean);
    stats.lo.push_back(m.lo);
    stats.hi.push_back(m.hi);
  }
  return stats;
}

template <typename F>
std::vector<double> Collect(const std::vector<RunRecord>& runs, F&& f) {
  std::vector<double> out;
  out.reserve(runs.size());
  for (const RunRecord& r : runs) out.push_back(f(r));
  return out;
}

}  // namespace

std::string SpecKey(const std::string& game_name, const LearnerSpec& spec) {
  const RunConfig& c = spec.config;
  std::string key = game_name + "|" + spec.algorithm + "|" + spec.agent2;
  for (const ConfigField& field : ConfigFields()) {
    if (field.name == "algorithm") continue;  // spec.algorithm is the one that runs
    key += '|';  // appended apart: GCC 12's -Wrestrict misfires on "|" + string&&
    key += field.get(c);
  }
  return key;
}

std::unique_ptr<Learner> MakeSpecLearner(GamePtr game, const LearnerSpec& spec, std::uint64_t seed,
                                         int run) {
  if (!spec.agent2.empty()) {
    return MakePairedLearner(std::move(game), spec.config, seed, run, spec.algorithm, spec.agent2);
  }
  RunConfig config = spec.config;
  config.algorithm = spec.algorithm;
  return FindAlgorithm(spec.algorithm).make(std::move(game), config, seed, run);
}

const char* MetricName(Metric metric) {
  static const char* const kNames[kNumMetrics] = {"reward_1",        "collisions", "start_entropy",
                                                  "general_entropy", "nash_rate",  "steps"};
  return kNames[static_cast<int>(metric)];
}

int CurveResult::nash_paths() const {
  int count = 0;
  for (const RunRecord& r : runs) count += r.nash_path ? 1 : 0;
  return count;
}

int CurveResult::locked_runs() const {
  int count = 0;
  for (const RunRecord& r : runs) count += r.locked ? 1 : 0;
  return count;
}

std::vector<double> CurveResult::late_rewards() const {
  return Collect(runs, [](const RunRecord& r) { return r.late_reward; });
}
std::vector<double> CurveResult::mean_rewards() const {
  return Collect(runs, [](const RunRecord& r) { return r.mean_reward; });
}
std::vector<double> CurveResult::mean_collisions() const {
  return Collect(runs, [](const RunRecord& r) { return r.mean_collisions; });
}
std::vector<double> CurveResult::late_collisions() const {
  return Collect(runs, [](const RunRecord& r) { return r.late_collisions; });
}

namespace {

CurveResult ReduceCurve(std::vector<RunTrace>& traces, double run_seconds) {
  CurveResult result;
  for (int m = 0; m < kNumMetrics; ++m) {
    if (!traces.front().values[m].empty()) result.series[m] = Reduce(traces, m);
  }
  for (RunTrace& t : traces) result.runs.push_back(std::move(t.record));
  result.run_seconds = run_seconds;
  return result;
}

// The in-flight state of one job: its traces until the last run is in, then
// reduced and freed, so memory holds only the few curves being worked on.
struct PendingCurve {
  std::vector<RunTrace> traces;
  std::atomic<int> left{0};
  std::atomic<long> micros{0};
};

}  // namespace

std::vector<CurveResult> RunCurves(const std::vector<CurveJob>& jobs, int threads, ProgressBar* progress) {
  LAMAS_CHECK(threads >= 1, "curves need at least one thread");
  std::vector<std::pair<int, int>> tasks;  // (job, run), in job order
  std::vector<PendingCurve> pending(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const CurveJob& job = jobs[j];
    LAMAS_CHECK(job.game != nullptr && job.runs >= 1, "a curve needs a game and runs");
    MakeSpecLearner(job.game, job.spec, job.seed, 0);  // fail on a bad name before starting threads
    pending[j].traces.resize(job.runs);
    pending[j].left = job.runs;
    for (int run = 0; run < job.runs; ++run) tasks.emplace_back(static_cast<int>(j), run);
  }
  std::vector<CurveResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      const auto [j, run] = tasks[t];
      PendingCurve& curve = pending[j];
      try {
        Stopwatch clock;
        curve.traces[run] = TraceOne(jobs[j], run);
        curve.micros += static_cast<long>(clock.seconds() * 1e6);
        if (--curve.left == 0) {
          results[j] = ReduceCurve(curve.traces, static_cast<double>(curve.micros) / 1e6);
          std::vector<RunTrace>().swap(curve.traces);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = tasks.size();
      }
      if (progress != nullptr) progress->advance();
    }
  };
  // Runs of all curves share one pool, so no core idles at the tail of a curve.
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min<std::size_t>(threads, tasks.size()); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

CurveResult RunCurve(const CurveJob& job, int threads, ProgressBar* progress) {
  return std::move(RunCurves({job}, threads, progress).front());
}

}  // namespace lamas
