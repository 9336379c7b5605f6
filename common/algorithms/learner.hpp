// File: learner.hpp
// What every algorithm looks like to the experiment runner: one Learner is one
// independent run of one algorithm on one game. It plays and learns an episode at
// a time and exposes its current greedy joint policy. All its randomness comes
// from CounterRng(seed, run) (design S7), so a run's output is a pure function of
// (game, config, seed, run).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/algorithms/run_config.hpp"
#include "common/core/markov_game.hpp"
#include "common/core/sha256.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

// Design S9: the metrics of one episode.
struct EpisodeMetrics {
  int steps = 0;
  std::array<double, kMaxAgents> reward{};  // summed over the episode, per agent
  int collisions = 0;
  double start_entropy = 0.0;    // bits, agent 1's automaton at the start state, episode end
  double general_entropy = 0.0;  // bits, mean local entropy over all automata, episode end
  std::int64_t la_updates = 0;   // automaton (or table) updates in this episode
};

class Learner {
 public:
  virtual ~Learner() = default;
  // Plays and learns episode `episode` (0-based).
  virtual EpisodeMetrics run_episode(int episode) = 0;
  virtual JointPolicy greedy_policy() const = 0;
  // greedy_policy().action(s, agent) for non-terminal s, without building the
  // policy (what NashPathJudge reads between the episodes that change it).
  virtual int greedy_action(StateId s, int agent) const = 0;
  // Feeds the learner's table to `sha` (for LA: every automaton in order of state
  // then agent, each probability an IEEE-754 little-endian double).
  virtual void hash_table(Sha256& sha) const = 0;
  // Spreads each of the run's steps over at most `threads` threads where the
  // learner can do so without changing any output (LaLearner); the others
  // ignore it. Called between episodes.
  virtual void set_threads_per_run(int /*threads*/) {}
};

using LearnerFactory = std::function<std::unique_ptr<Learner>(
    GamePtr game, const RunConfig& config, std::uint64_t seed, int run)>;

struct AlgorithmEntry {
  std::string name;
  std::string summary;
  LearnerFactory make;
};

// Explicit registry (no static self-registration).
class AlgorithmRegistry {
 public:
  void add(AlgorithmEntry entry);
  const AlgorithmEntry* find(const std::string& name) const;
  const std::vector<AlgorithmEntry>& entries() const { return entries_; }

 private:
  std::vector<AlgorithmEntry> entries_;
};

}  // namespace lamas
