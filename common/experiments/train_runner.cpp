#include "common/experiments/train_runner.hpp"

#include <atomic>
#include <thread>

#include "common/core/error.hpp"
#include "common/eval/evaluation.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/algorithms.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/resource_usage.hpp"

namespace lamas {
namespace {

int EpisodesToNash(const std::vector<std::uint8_t>& nash_after_episode) {
  int kept_from = -1;
  for (int e = static_cast<int>(nash_after_episode.size()) - 1; e >= 0 && nash_after_episode[e]; --e) {
    kept_from = e;
  }
  return kept_from < 0 ? -1 : kept_from + 1;
}

}  // namespace

void CheckTotalThreads(int threads, int threads_per_run) {
  if (static_cast<long long>(threads) * threads_per_run > kMaxTrainThreads) {
    throw UsageError("--threads x --threads-per-run must be at most " + std::to_string(kMaxTrainThreads) +
                     ", got " + std::to_string(threads) + " x " + std::to_string(threads_per_run));
  }
}

void ValidateRequest(const TrainRequest& request) {
  LAMAS_CHECK(request.game != nullptr, "a request needs a game");
  if (request.runs < 1) throw UsageError("--runs must be >= 1");
  if (request.threads < 1) throw UsageError("--threads must be >= 1");
  if (request.threads_per_run < 1) throw UsageError("--threads-per-run must be >= 1");
  CheckTotalThreads(request.threads, request.threads_per_run);
  if (request.config.episodes < 1) throw ParameterError("episodes", "must be >= 1, got " + std::to_string(request.config.episodes));
  if (request.config.max_steps < 1) throw ParameterError("max_steps", "must be >= 1, got " + std::to_string(request.config.max_steps));
}

void JudgeFinalPolicy(const MarkovGame& game, RunOutcome& outcome) {
  outcome.nash_path = FollowsNashPath(game, outcome.final_policy);
  outcome.nash_conv = JudgePolicy(game, outcome.final_policy, game.start_state()).nash_conv;
}

RunOutcome RunOne(const TrainRequest& request, int run) {
  const AlgorithmEntry& algorithm = FindAlgorithm(request.config.algorithm);
  std::unique_ptr<Learner> learner = algorithm.make(request.game, request.config, request.seed, run);
  learner->set_threads_per_run(request.threads_per_run);
  RunOutcome outcome;
  outcome.episodes.reserve(request.config.episodes);
  NashPathJudge judge(*request.game);
  for (int e = 0; e < request.config.episodes; ++e) {
    if (request.stop != nullptr && request.stop->load()) return {};  // unfinished: no table hash
    outcome.episodes.push_back(learner->run_episode(e));
    outcome.la_updates += outcome.episodes.back().la_updates;
    if (request.track_nash) {
      outcome.nash_after_episode.push_back(judge.follows_greedy(*learner));
    }
  }
  outcome.final_policy = learner->greedy_policy();
  JudgeFinalPolicy(*request.game, outcome);
  if (request.track_nash) outcome.episodes_to_nash = EpisodesToNash(outcome.nash_after_episode);
  Sha256 sha;
  learner->hash_table(sha);
  outcome.table_sha256 = sha.hex_digest();
  return outcome;
}

TrainReport RunTraining(const TrainRequest& request) {
  ValidateRequest(request);
  FindAlgorithm(request.config.algorithm);  // fail before starting threads
  TrainReport report;
  report.request = request;
  report.runs.resize(request.runs);
  Stopwatch clock;
  ProgressBar progress("runs", request.runs, request.progress);
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (int run = next++; run < request.runs; run = next++) {
      if (request.stop != nullptr && request.stop->load()) break;
      try {
        report.runs[run] = RunOne(request, run);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = request.runs;
      }
      progress.advance();
    }
  };
  std::vector<std::thread> pool;
  const int threads = std::min(request.threads, request.runs);
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (request.stop != nullptr && request.stop->load()) {
    std::size_t finished = 0;
    while (finished < report.runs.size() && !report.runs[finished].table_sha256.empty()) ++finished;
    report.interrupted = finished < report.runs.size();
    report.runs.resize(finished);
  }
  report.wall_seconds = clock.seconds();
  report.peak_rss_bytes = PeakRssBytes();
  return report;
}

}  // namespace lamas
