#include "common/experiments/reproduce/executor.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>

#include "common/core/error.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/resource_usage.hpp"
#include "common/games/grid_games.hpp"

namespace lamas {
namespace {

const char* const kGames[] = {"gg1", "gg2"};

// The distinct jobs of a selection, in first-use order.
class JobList {
 public:
  std::string add(const GamePtr& game, const LearnerSpec& spec, std::uint64_t seed, int runs, bool track) {
    std::string key = SpecKey(game->name(), spec);
    if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
      keys_.push_back(key);
      jobs_.push_back(CurveJob{game, spec, seed, runs, track});
      total_runs_ += runs;
    }
    return key;
  }
  const std::vector<std::string>& keys() const { return keys_; }
  const std::vector<CurveJob>& jobs() const { return jobs_; }
  long total_runs() const { return total_runs_; }

 private:
  std::vector<std::string> keys_;
  std::vector<CurveJob> jobs_;
  long total_runs_ = 0;
};

FigureData PlanFigure(const Experiment& experiment, const GamePtr& game, std::vector<Series> series,
                      std::uint64_t seed, int runs, JobList& jobs) {
  FigureData figure{&experiment, game, {}};
  for (Series& s : series) {
    std::string key = jobs.add(game, s.spec, seed, runs, /*track=*/true);
    figure.series.push_back(PlottedSeries{std::move(s), std::move(key)});
  }
  return figure;
}

TableData PlanTable(const OfflineTable& table, const Scale& scale, std::uint64_t seed, JobList& jobs) {
  TableData data{&table, GameByName(table.game), {}};
  for (const TableRow& row : table.rows) {
    TableRowData r{&row, jobs.add(data.game, TableSpec(row, scale), seed, scale.offline_trials, false), ""};
    if (row.agent2.empty()) {
      r.lrep_key = jobs.add(data.game, TableSpec(row, scale, true), seed, scale.offline_trials, false);
    }
    data.rows.push_back(std::move(r));
  }
  return data;
}

}  // namespace

double CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double LoadAverage() {
  double load[1] = {-1.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

Selection ParseSelection(const std::string& text) {
  Selection s;
  if (text == "all") {
    for (int i = 1; i <= 10; ++i) s.experiments.push_back(i);
    s.tables = {1, 2};
    return s;
  }
  if (text == "table1" || text == "table2") {
    s.tables.push_back(text.back() - '0');
    return s;
  }
  for (int i = 1; i <= 10; ++i) {
    if (text == std::to_string(i)) {
      s.experiments.push_back(i);
      return s;
    }
  }
  throw UsageError("unknown --experiment '" + text + "': expected 1..10, table1, table2, all or scaling");
}

GamePtr GameByName(const std::string& name) {
  if (name == "gg1") return MakeGG1();
  LAMAS_CHECK(name == "gg2", "the reproduction knows gg1 and gg2 only");
  return MakeGG2();
}

const CurveResult& Results::curve(const std::string& key) const {
  const auto it = curves.find(key);
  LAMAS_CHECK(it != curves.end(), "no curve was run for " + key);
  return it->second;
}

Results RunSelection(const Selection& selection, const Scale& scale, std::uint64_t seed, int threads,
                     bool progress) {
  if (threads < 1) throw UsageError("--threads must be >= 1");
  Results results;
  results.scale = scale;
  results.seed = seed;
  results.threads = threads;
  JobList jobs;
  for (int number : selection.experiments) {
    const Experiment& experiment = FindExperiment(number);
    for (const char* name : kGames) {
      const GamePtr game = GameByName(name);
      results.figures.push_back(PlanFigure(experiment, game, ExperimentSeries(experiment, *game, scale),
                                           seed, scale.online_runs, jobs));
      if (number != 1) continue;
      std::vector<Series> lrep = ExperimentSeries(experiment, *game, scale);
      for (Series& s : lrep) s.spec.config = LrepConfig(s.spec.config);
      results.lrep_ablation.push_back(PlanFigure(experiment, game, lrep, seed, scale.online_runs, jobs));
    }
  }
  for (int number : selection.tables) {
    results.tables.push_back(PlanTable(OfflineTables()[number - 1], scale, seed, jobs));
  }
  results.load_before = LoadAverage();
  Stopwatch clock;
  const double cpu_before = CpuSeconds();
  ProgressBar bar("runs", jobs.total_runs(), progress);
  std::vector<CurveResult> curves = RunCurves(jobs.jobs(), threads, &bar);
  for (std::size_t j = 0; j < curves.size(); ++j) results.curves.emplace(jobs.keys()[j], std::move(curves[j]));
  results.wall_seconds = clock.seconds();
  results.cpu_seconds = CpuSeconds() - cpu_before;
  results.load_after = LoadAverage();
  return results;
}

}  // namespace lamas
