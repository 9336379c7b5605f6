#include "services/lamas/run_flags.hpp"

#include <thread>

#include "common/algorithms/dummy_agents.hpp"
#include "common/automata/s_model.hpp"
#include "common/core/error.hpp"
#include "common/games/registry.hpp"

namespace lamas {
namespace {

template <typename T>
T Pick(const std::string& flag, const std::string& value,
       std::initializer_list<std::pair<const char*, T>> choices) {
  std::string names;
  for (const auto& [name, result] : choices) {
    if (value == name) return result;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw UsageError(flag + " must be one of " + names + "; got '" + value + "'");
}

int ParseDummies(const std::string& value, const MarkovGame& game) {
  if (value == "max") return ResolveDummyStates(game, -1);
  try {
    std::size_t used = 0;
    const int count = std::stoi(value, &used);
    if (used == value.size()) return ResolveDummyStates(game, count);
  } catch (const std::logic_error&) {
  }
  throw UsageError("--dummies must be a count or 'max'; got '" + value + "'");
}

}  // namespace

void AddRunFlags(CLI::App& command, RunFlags& f, bool with_runs) {
  command.add_option("--game", f.game, "built-in game, .textproto or .grid file")->capture_default_str();
  command.add_option("--algorithm", f.algorithm, "basic|stigmergy|entropy|proposed or a baseline")
      ->capture_default_str();
  command.add_option("--episodes", f.episodes, "episodes per run")->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--seed", f.seed, "randomness seed")->capture_default_str();
  command.add_option("--a", f.a, "reward parameter of the S-model scheme, (0, 1]")->capture_default_str();
  command.add_option("--b", f.b, "penalty parameter, [0, 1] (0: L_R-I)")->capture_default_str();
  command.add_option("--scheme", f.scheme, "lri|lrp|lrep: set --b from --a (lrep: b = epsilon a)");
  command.add_option("--epsilon", f.epsilon, "L_R-eP factor: b = epsilon a")->capture_default_str();
  command.add_option("--K", f.K, "entropy exponent of Eq. (13), >= 0")->capture_default_str();
  command.add_option("--K-growth", f.K_growth, "added to K after every episode (Experiment 9)")
      ->capture_default_str();
  command.add_option("--dummies", f.dummies, "dummy states: a count in 0..m-1 or 'max'")->capture_default_str();
  command.add_option("--dummy-mode", f.dummy_mode, "anchored|walking")->capture_default_str();
  command.add_option("--reward-normalization", f.normalization, "immediate|cumulative")->capture_default_str();
  command.add_option("--start", f.start, "fixed (the game's start state) | random")->capture_default_str();
  command.add_option("--max-steps", f.max_steps, "steps per episode at most")->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--alpha", f.alpha, "Q-learning rate; <= 0 means 1/n(s,a)")->capture_default_str();
  command.add_option("--gamma", f.gamma, "Q-learning discount")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  command.add_option("--q-epsilon", f.q_epsilon, "epsilon-greedy exploration; < 0 means 1/(1+n(s))")
      ->capture_default_str();
  command.add_flag("--explore-uniform", f.explore_uniform, "baselines act uniformly at random (offline)");
  command.add_option("--nash-selection", f.nash_selection, "first|second|best-expected")->capture_default_str();
  command.add_option("--disagreement", f.disagreement, "Nash bargaining disagreement point")->capture_default_str();
  if (with_runs) {
    command.add_option("--runs", f.runs, "independent runs")->capture_default_str()->check(CLI::PositiveNumber);
    command.add_option("--threads", f.threads, "worker threads (0: every core)")->capture_default_str()
        ->check(CLI::NonNegativeNumber);
  }
}

RunConfig ToRunConfig(const RunFlags& f, const MarkovGame& game) {
  RunConfig c;
  c.algorithm = f.algorithm;
  c.episodes = f.episodes;
  c.max_steps = f.max_steps;
  c.a = f.a;
  c.b = f.b;
  if (!f.scheme.empty()) {
    c.b = Pick<double>("--scheme", f.scheme, {{"lri", 0.0}, {"lrp", f.a}, {"lrep", f.epsilon * f.a}});
  }
  if (!(f.K >= 0.0)) throw UsageError("--K must be >= 0; got " + std::to_string(f.K));
  c.K = f.K;
  c.K_growth = f.K_growth;
  c.dummy_states = ParseDummies(f.dummies, game);
  c.dummy_mode = Pick<DummyMode>("--dummy-mode", f.dummy_mode,
                                 {{"anchored", DummyMode::kAnchored}, {"walking", DummyMode::kWalking}});
  c.normalization = Pick<Normalization>(
      "--reward-normalization", f.normalization,
      {{"immediate", Normalization::kImmediate}, {"cumulative", Normalization::kCumulative}});
  c.start = Pick<StartMode>("--start", f.start, {{"fixed", StartMode::kFixed}, {"random", StartMode::kRandom}});
  c.alpha = f.alpha;
  c.gamma = f.gamma;
  c.epsilon = f.q_epsilon;
  c.explore_uniform = f.explore_uniform;
  c.nash_selection = Pick<std::string>("--nash-selection", f.nash_selection,
                                       {{"first", "first"}, {"second", "second"}, {"best-expected", "best-expected"}});
  c.disagreement = f.disagreement;
  LinearScheme scheme{c.a, c.b};
  ValidateScheme(scheme);
  return c;
}

TrainRequest ToTrainRequest(const RunFlags& f) {
  TrainRequest request;
  request.game = LoadGame(f.game);
  request.config = ToRunConfig(f, *request.game);
  request.seed = f.seed;
  request.runs = f.runs;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  request.threads = f.threads == 0 ? cores : f.threads;
  return request;
}

}  // namespace lamas
