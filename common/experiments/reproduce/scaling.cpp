#include "common/experiments/reproduce/scaling.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <mutex>
#include <thread>

#include "common/core/error.hpp"
#include "common/eval/evaluation.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/reproduce/executor.hpp"
#include "common/experiments/reproduce/lock_in.hpp"
#include "common/experiments/reproduce/plan.hpp"
#include "common/experiments/resource_usage.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/scaling_games.hpp"

namespace lamas {
namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

ScalingGame FixedGame(const std::string& name, const std::string& summary, int episodes, GamePtr game) {
  return ScalingGame{name, summary, episodes, true, [game](std::uint64_t, int) { return game; }};
}

// The ladder, smallest first; episodes per run at each scale.
std::vector<ScalingGame> Ladder(const std::vector<int>& episodes) {
  const RandomGameSpec random;
  return {
      FixedGame("gg1", "Hu & Wellman GG1, 3x3, 2 agents", episodes[0], MakeGG1()),
      FixedGame("gg2", "Hu & Wellman GG2, 3x3, 2 agents, barriers", episodes[1], MakeGG2()),
      FixedGame("grid4", "4x4, 2 agents, goals in the opposite corners", episodes[2], MakeCornerGrid(4, 2)),
      FixedGame("grid5", "5x5, 2 agents, goals in the opposite corners", episodes[3], MakeCornerGrid(5, 2)),
      FixedGame("grid6", "6x6, 2 agents, goals in the opposite corners", episodes[4], MakeCornerGrid(6, 2)),
      FixedGame("grid4x3", "4x4, 3 agents, two corner goals and a crossing third", episodes[5],
            MakeCornerGrid(4, 3)),
      ScalingGame{RandomGameName(random),
                  "random general-sum games: 50 states, 2 agents, 3 actions, 2 next states per joint "
                  "action, rewards in [0, 1]; run r plays the game of seed + r",
                  episodes[6], false,
                  [random](std::uint64_t seed, int run) {
                    RandomGameSpec spec = random;
                    spec.seed = seed + static_cast<std::uint64_t>(run);
                    return MakeRandomGame(spec);
                  }},
  };
}

std::vector<ScalingVariant> Variants() {
  RunConfig paper;  // the paper's best setting: a = 0.05, b = 0, K = 1, maximum anchored dummies
  paper.a = 0.05;
  paper.b = 0.0;
  paper.K = 1.0;
  paper.dummy_states = -1;
  RunConfig walking = paper;
  walking.dummy_mode = DummyMode::kWalking;
  RunConfig few_walkers = walking;
  few_walkers.dummy_states = 8;
  RunConfig growing = paper;
  growing.K_growth = 0.01;
  RunConfig q;
  q.alpha = 0.1;
  q.gamma = 0.99;
  q.epsilon = 0.1;
  q.nash_selection = "first";
  return {
      {"anchored", "proposed: anchored max dummies, L_R-I, K=1 (paper)", {"proposed", "", paper}},
      {"walking", "proposed: walking max dummies", {"proposed", "", walking}},
      {"walking8", "proposed: 8 walking dummy groups", {"proposed", "", few_walkers}},
      {"lrep", "proposed: anchored, L_R-eP b=a/10", {"proposed", "", LrepConfig(paper)}},
      {"kgrow", "proposed: anchored, K=1+0.01*episode", {"proposed", "", growing}},
      {"entropy", "entropy only (Alg. 2)", {"entropy", "", paper}},
      {"nash-q", "Nash-Q", {"nash-q", "", q}},
      {"abtahi", "Abtahi", {"abtahi", "", paper}},
  };
}

// Automata moved off uniform, and automata that are certain, as fractions.
void Coverage(const ProbabilityTable& table, double& touched, double& certain) {
  int moved = 0, sure = 0;
  for (AutomatonId id = 0; id < table.num_automata(); ++id) {
    const std::span<const double> p = table.probabilities(id);
    const double uniform = 1.0 / static_cast<double>(p.size());
    double top = 0.0;
    bool off = false;
    for (double v : p) {
      top = std::max(top, v);
      off = off || std::abs(v - uniform) > 1e-12;
    }
    moved += off ? 1 : 0;
    sure += top >= kLockInCertainty ? 1 : 0;
  }
  const double n = std::max(1, table.num_automata());
  touched = moved / n;
  certain = sure / n;
}

// The first index from which every flag to the end holds; -1 when the last fails.
int KeptFrom(const std::vector<bool>& flags) {
  int from = -1;
  for (int i = static_cast<int>(flags.size()) - 1; i >= 0 && flags[i]; --i) from = i;
  return from;
}

std::vector<int> CheckpointEpisodes(int episodes, int checkpoints) {
  std::vector<int> out{0};
  for (int k = 1; k <= checkpoints; ++k) {
    const int e = static_cast<int>(std::lround(static_cast<double>(k) * episodes / checkpoints));
    if (e > out.back()) out.push_back(e);
  }
  return out;
}

ScalingRun RunOne(const ScalingGame& g, const ScalingVariant& v, const std::vector<int>& checkpoints,
                  std::uint64_t seed, int run) {
  const GamePtr game = g.make(seed, run);
  LearnerSpec spec = v.spec;
  spec.config.episodes = g.episodes;
  std::unique_ptr<Learner> learner = MakeSpecLearner(game, spec, seed, run);
  const ProbabilityTable* table = AutomataOf(*learner);
  NashPathJudge judge(*game);
  ScalingRun r;
  r.states = static_cast<int>(NonTerminalStates(*game).size());
  r.automata = table != nullptr ? table->num_automata() : r.states * game->num_agents();
  std::vector<bool> solved, on_path(g.episodes, false);
  std::vector<double> seconds_after(g.episodes + 1, 0.0);  // learning time after e episodes
  std::int64_t updates = 0;
  double entropy = 0.0;
  std::size_t next = 0;
  for (int e = 0;; ++e) {
    if (next < checkpoints.size() && checkpoints[next] == e) {
      const JointPolicy policy = learner->greedy_policy();
      const double conv = JudgePolicy(*game, policy, game->start_state()).nash_conv;
      r.nash_conv.push_back(conv);
      solved.push_back(conv <= kSolvedNashConv);
      r.general_entropy.push_back(entropy);
      if (table != nullptr) {
        double touched = 0, certain = 0;
        Coverage(*table, touched, certain);
        r.touched.push_back(touched);
        r.certain.push_back(certain);
      }
      ++next;
    }
    if (e == g.episodes) break;
    const double start = ThreadCpuSeconds();
    const EpisodeMetrics m = learner->run_episode(e);
    seconds_after[e + 1] = seconds_after[e] + (ThreadCpuSeconds() - start);
    updates += m.la_updates;
    entropy = table != nullptr ? m.general_entropy : 0.0;
    if (g.grid) on_path[e] = judge.follows_greedy(*learner);
  }
  const JointPolicy final_policy = learner->greedy_policy();
  r.final_nash_conv = r.nash_conv.back();
  r.seconds = seconds_after.back();
  r.updates_per_automaton = static_cast<double>(updates) / std::max(1, r.automata);
  if (const int k = KeptFrom(solved); k >= 0) {
    r.episodes_to_solved = checkpoints[k];
    r.seconds_to_solved = seconds_after[checkpoints[k]];
  }
  if (g.grid) {
    r.nash_path = on_path.back();
    if (const int e = KeptFrom(on_path); e >= 0) {
      r.episodes_to_nash_path = e + 1;
      r.seconds_to_nash_path = seconds_after[e + 1];
    }
    r.locked = DetectLockIn(*game, final_policy, table).locked;
  }
  return r;
}

template <typename Pred>
int CountRuns(const std::vector<ScalingRun>& runs, Pred&& pred) {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), pred));
}

}  // namespace

ScalingScale ScalingScaleByName(const std::string& name) {
  // Episodes per run: GG1, GG2, grid4, grid5, grid6, grid4x3, random50.
  if (name == "quick") return {"quick", 6, 10, Ladder({300, 300, 200, 120, 50, 30, 200}), Variants()};
  if (name == "paper") return {"paper", 30, 20, Ladder({1000, 1000, 600, 400, 300, 200, 500}), Variants()};
  throw UsageError("unknown --scale '" + name + "': expected quick or paper");
}

int ScalingCell::solved() const {
  return CountRuns(runs, [](const ScalingRun& r) { return r.final_nash_conv <= kSolvedNashConv; });
}
int ScalingCell::nash_paths() const {
  return CountRuns(runs, [](const ScalingRun& r) { return r.nash_path; });
}
int ScalingCell::locked() const {
  return CountRuns(runs, [](const ScalingRun& r) { return r.locked; });
}

const ScalingCell& ScalingResults::cell(const std::string& game, const std::string& variant) const {
  for (const ScalingCell& c : cells) {
    if (scale.games[c.game].name == game && scale.variants[c.variant].id == variant) return c;
  }
  throw ContractViolation("no scaling cell " + game + " / " + variant);
}

ScalingResults RunScaling(const ScalingScale& scale, std::uint64_t seed, int threads, bool progress) {
  if (threads < 1) throw UsageError("--threads must be >= 1");
  ScalingResults results;
  results.scale = scale;
  results.seed = seed;
  results.threads = threads;
  std::vector<std::pair<int, int>> tasks;  // (cell, run)
  for (std::size_t g = 0; g < scale.games.size(); ++g) {
    for (std::size_t v = 0; v < scale.variants.size(); ++v) {
      ScalingCell cell;
      cell.game = static_cast<int>(g);
      cell.variant = static_cast<int>(v);
      cell.checkpoint_episodes = CheckpointEpisodes(scale.games[g].episodes, scale.checkpoints);
      LearnerSpec spec = scale.variants[v].spec;
      spec.config.episodes = scale.games[g].episodes;
      try {
        MakeSpecLearner(scale.games[g].make(seed, 0), spec, seed, 0);
      } catch (const UsageError& e) {
        cell.skipped = e.what();
      }
      if (cell.skipped.empty()) {
        cell.runs.resize(scale.runs);
        for (int r = 0; r < scale.runs; ++r) tasks.emplace_back(static_cast<int>(results.cells.size()), r);
      }
      results.cells.push_back(std::move(cell));
    }
  }
  // The larger games (later on the ladder) first, so no core idles at the tail.
  std::stable_sort(tasks.begin(), tasks.end(), [&](const auto& x, const auto& y) {
    return results.cells[x.first].game > results.cells[y.first].game;
  });
  results.load_before = LoadAverage();
  Stopwatch clock;
  const double cpu_before = CpuSeconds();
  ProgressBar bar("runs", static_cast<long>(tasks.size()), progress);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      const auto [c, run] = tasks[t];
      ScalingCell& cell = results.cells[c];
      try {
        cell.runs[run] = RunOne(scale.games[cell.game], scale.variants[cell.variant], cell.checkpoint_episodes,
                                seed, run);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = tasks.size();
      }
      bar.advance();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(tasks.size())); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  results.wall_seconds = clock.seconds();
  results.cpu_seconds = CpuSeconds() - cpu_before;
  results.load_after = LoadAverage();
  return results;
}

}  // namespace lamas
