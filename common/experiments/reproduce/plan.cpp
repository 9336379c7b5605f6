#include "common/experiments/reproduce/plan.hpp"

#include "common/core/error.hpp"
#include "common/experiments/reproduce/stats.hpp"

namespace lamas {
namespace {

RunConfig OnlineConfig(const Scale& scale) {
  RunConfig config;
  config.episodes = scale.online_episodes;
  config.a = 0.05;
  config.b = 0.0;
  config.K = 1.0;
  config.dummy_states = -1;
  config.start = StartMode::kFixed;
  return config;
}

Series Make(const std::string& label, const std::string& algorithm, const RunConfig& config) {
  return Series{label, LearnerSpec{algorithm, "", config}};
}

std::string Trimmed(double value) {
  std::string text = Fixed(value, 3);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

std::vector<Series> Ablation(const Scale& scale) {
  const RunConfig config = PaperProposedConfig(scale);
  return {Make("basic", "basic", config), Make("stigmergy only (Alg. 1)", "stigmergy", config),
          Make("entropy only (Alg. 2)", "entropy", config), Make("proposed", "proposed", config)};
}

std::vector<Series> DummyCounts(const MarkovGame& game, const Scale& scale) {
  const int m = static_cast<int>(NonTerminalStates(game).size());
  const int n = game.num_agents();
  std::vector<Series> out;
  for (int states : {m - 1, (m - 1) / 4, (m - 1) / 8, 0}) {
    RunConfig config = OnlineConfig(scale);
    config.a = 0.01;
    // The maximum is spelled -1 (`--dummies max`) so this curve is the same run as
    // Experiment 3's a = 0.01 curve and is computed once.
    config.dummy_states = states == m - 1 ? -1 : states;
    out.push_back(Make(std::to_string(states * n) + " dummies (" + std::to_string(states) + " states)",
                       "proposed", config));
  }
  return out;
}

std::vector<Series> LearningRates(const Scale& scale) {
  std::vector<Series> out;
  for (double a : {0.005, 0.01, 0.05, 0.1}) {
    RunConfig config = OnlineConfig(scale);
    config.a = a;
    out.push_back(Make("a=" + Trimmed(a), "proposed", config));
  }
  return out;
}

std::vector<Series> Exponents(const Scale& scale) {
  std::vector<Series> out;
  for (double K : {1.0, 3.0, 5.0, 10.0}) {
    RunConfig config = OnlineConfig(scale);
    config.K = K;
    out.push_back(Make("K=" + Trimmed(K), "proposed", config));
  }
  return out;
}

std::vector<Series> GrowingK(const Scale& scale) {
  std::vector<Series> out{Make("K=1 fixed", "proposed", OnlineConfig(scale))};
  for (double c : {0.005, 0.01}) {
    RunConfig config = OnlineConfig(scale);
    config.K_growth = c;
    out.push_back(Make("K=1+" + Trimmed(c) + "*episode", "proposed", config));
  }
  return out;
}

std::vector<Series> MethodComparison(const Scale& scale) {
  RunConfig q = OnlineConfig(scale);
  q.alpha = 0.1;
  q.gamma = 0.99;
  q.epsilon = 0.1;
  q.explore_uniform = false;
  q.nash_selection = "first";
  return {Make("proposed", "proposed", PaperProposedConfig(scale)),
          Make("Abtahi", "abtahi", PaperProposedConfig(scale)), Make("Nash-Q", "nash-q", q),
          Make("Nash bargaining", "nash-bargaining", q)};
}

const std::string kBest = "a = 0.05, K = 1, maximum dummies (the paper's best setting)";

}  // namespace

Scale ScaleByName(const std::string& name) {
  // quick keeps the online episode count so that verdicts are taken at the same
  // point of learning as at paper scale; only the number of runs shrinks. Ten runs
  // keep the whole `--experiment all` near 90 CPU seconds (its cost is mostly
  // Experiment 4's K > 1 runs, which lock in and play every episode to the step
  // cap), so it fits in the test suite; offline, 20 trials resolve the lock-in rate.
  if (name == "quick") return Scale{"quick", 10, 1000, 20, 2000};
  if (name == "paper") return Scale{"paper", 200, 1000, 100, 5000};
  throw UsageError("unknown --scale '" + name + "': expected quick or paper");
}

RunConfig PaperProposedConfig(const Scale& scale) { return OnlineConfig(scale); }

RunConfig LrepConfig(RunConfig config) {
  config.b = config.a / 10.0;
  return config;
}

const std::vector<Experiment>& OnlineExperiments() {
  using M = Metric;
  static const std::vector<Experiment> experiments = {
      {1, "7.2.2.1", "the role of entropy and stigmergy (ablation)",
       "\"introducing each of the concepts of entropy or stigmergy into the basic algorithm ... "
       "improves the performance\"; entropy-only beats stigmergy-only; \"the best results are "
       "achieved when the proposed algorithm is used\"",
       {M::kReward1}, kBest},
      {2, "7.2.2.2", "the number of dummy agents",
       "\"the increase in the number of dummy agents leads to improvement of performance\"",
       {M::kReward1}, "a = 0.01, K = 1; dummy agents (m-1)n, (m-1)n/4, (m-1)n/8, 0"},
      {3, "7.2.2.3", "the learning parameter a",
       "\"the best result is obtained for GG1 and GG2 when a is set to 0.05\"", {M::kReward1},
       "K = 1, maximum dummies; a in {0.005, 0.01, 0.05, 0.1}"},
      {4, "7.2.2.4", "the exploration parameter K",
       "\"the proposed algorithm on both games performs better when K has a small value\"",
       {M::kReward1}, "a = 0.05, maximum dummies; K in {1, 3, 5, 10}"},
      {5, "7.2.2.5", "the learning parameter a, collisions",
       "\"the best result [fewest collisions] is obtained for both GG1 and GG2 when a = 0.05\"",
       {M::kCollisions}, "the runs of Experiment 3"},
      {6, "7.2.2.6", "the exploration parameter K, collisions",
       "\"the minimum number of collisions is obtained for both GG1 and GG2 when K = 1\"",
       {M::kCollisions}, "the runs of Experiment 4"},
      {7, "7.2.2.7", "entropy of agent 1 at (0 2) and its reward",
       "\"as the entropy of the action probability vector ... decreases the amount of reward "
       "received increases\"",
       {M::kStartEntropy, M::kReward1}, kBest},
      {8, "7.2.2.8", "the general entropy",
       "\"the general entropy (or the uncertainty of the strategy) is decreasing during the "
       "learning process\"",
       {M::kGeneralEntropy}, kBest},
      {9, "7.2.2.9", "growing K (exploration, then exploitation)",
       "\"when the agents start by exploration and gradually shift to greater exploitation (by "
       "increasing the value of K) a performance improvement is achievable\"",
       {M::kReward1}, "a = 0.05, maximum dummies; K = 1 fixed vs K = 1 + c * episode"},
      {10, "7.2.2.10", "comparison with Nash-Q, Nash bargaining and Abtahi's algorithm",
       "\"for both games, the proposed algorithm has higher performance and then comes Abtahi's "
       "algorithm\"",
       {M::kReward1},
       "proposed and Abtahi: a = 0.05, b = 0, K = 1; Nash-Q and Nash bargaining: alpha = 0.1, "
       "gamma = 0.99, epsilon-greedy with epsilon = 0.1, first equilibrium, disagreement point 0"},
  };
  return experiments;
}

const Experiment& FindExperiment(int number) {
  LAMAS_CHECK(number >= 1 && number <= 10, "experiments are numbered 1..10");
  return OnlineExperiments()[number - 1];
}

std::string FigureOf(const Experiment& experiment, const std::string& game_name) {
  if (experiment.number == 10) return game_name == "gg2" ? "18" : "17";
  return std::to_string(experiment.number + 7);
}

std::vector<Series> ExperimentSeries(const Experiment& experiment, const MarkovGame& game,
                                     const Scale& scale) {
  switch (experiment.number) {
    case 1: return Ablation(scale);
    case 2: return DummyCounts(game, scale);
    case 3:
    case 5: return LearningRates(scale);
    case 4:
    case 6: return Exponents(scale);
    case 7:
    case 8: return {Make("proposed", "proposed", PaperProposedConfig(scale))};
    case 9: return GrowingK(scale);
    default: return MethodComparison(scale);
  }
}

const std::vector<OfflineTable>& OfflineTables() {
  static const std::vector<OfflineTable> tables = {
      {1,
       "gg1",
       {{"Single-Q / Single-Q", "single-q", "single-q", 50, 20, "Single vs Single", false},
        {"Nash-Q / Single-Q", "nash-q-first", "single-q", 72, 60,
         "Single vs First Nash (the Nash-Single rows average 62)", false},
        {"Nash-Q / Nash-Q", "nash-q-first", "nash-q-first", 100, 100, "First Nash vs First Nash", false},
        {"proposed / proposed", "proposed", "", 100, -1, "", false},
        {"Nash-Q / Nash-Q (second equilibrium)", "nash-q-second", "nash-q-second", -1, 100,
         "Second Nash vs Second Nash", true}}},
      {2,
       "gg2",
       {{"Single-Q / Single-Q", "single-q", "single-q", 24, 50, "Single vs Single", false},
        {"Nash-Q / Single-Q", "nash-q-first", "single-q", 45, 54,
         "Single vs First Nash (the Nash-Single rows average 51.3)", false},
        {"Nash-Q / Nash-Q", "nash-q-first", "nash-q-first", 100, 68, "First Nash vs First Nash", false},
        {"proposed / proposed", "proposed", "", 100, -1, "", false},
        {"Nash-Q / Nash-Q (second equilibrium)", "nash-q-second", "nash-q-second", -1, 90,
         "Second Nash vs Second Nash", true}}},
  };
  return tables;
}

LearnerSpec TableSpec(const TableRow& row, const Scale& scale, bool lrep) {
  if (row.agent2.empty()) {
    RunConfig config = PaperProposedConfig(scale);
    if (lrep) config = LrepConfig(config);
    config.episodes = scale.offline_episodes;
    config.start = StartMode::kRandom;
    return LearnerSpec{row.agent1, "", config};
  }
  RunConfig config;
  config.episodes = scale.offline_episodes;
  config.start = StartMode::kRandom;
  config.explore_uniform = true;
  config.alpha = 0.0;  // 1 / n(s, a1, a2), Hu & Wellman's offline rate
  config.gamma = 0.99;
  return LearnerSpec{row.agent1, row.agent2, config};
}

}  // namespace lamas
