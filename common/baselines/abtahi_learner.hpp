// File: abtahi_learner.hpp
// Abtahi & Meybodi (2008) as given in Fig. 1 of the seed paper: one learning
// automaton per (non-terminal state, agent) over the agent's legal actions; agents
// act by sampling their automata; at the end of an episode each agent's path is
// rewarded or penalised as a whole with the P-model linear scheme (Eq. 5 on
// reward, Eq. 6 on penalty, a = config.a, b = config.b; applied as the S-model
// update with beta = 0 or 1, which is the same map).
//
// Cost and comparison, per agent j at the end of an episode:
// * j reached its own goal (its bit in the last outcome's goal mask): cost
//   CP = t / R_G with t the episode's steps and R_G = reward_bounds(j).max. The
//   path is rewarded if CP < T(j), else penalised; then
//   T(j) += (CP - T(j)) / c_j with c_j the number of costs j has had so far, so
//   T(j) is the running mean of j's path costs (Fig. 1 divides by the episode
//   counter, which is the same in its MMDP setting where every episode ends at
//   the goal). T(j) starts at 0, so a first path is always penalised.
// * j did not reach its goal (another agent ended the episode, or max_steps ran
//   out): its path is penalised and T(j) is left alone (its cost is undefined).
// The path is every (state, action) j visited in the episode, in order, a state
// visited k times being updated k times.
//
// Draws: action (step, kBaseline, state, agent). Greedy action: argmax of the
// automaton (ties lowest). Metrics: start_entropy of agent 1's automaton at
// game.start_state(), general_entropy the mean over all automata, la_updates the
// automaton updates. hash_table: every automaton, state then agent order.
//
// Example:
//   RunConfig config;  // a = 0.05, b = 0: L_R-I
//   AbtahiLearner learner(MakeGG1(), config, /*seed=*/1, /*run=*/0);
//   for (int e = 0; e < 2000; ++e) learner.run_episode(e);
#pragma once

#include <utility>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/automata/probability_table.hpp"
#include "common/baselines/episode_runner.hpp"

namespace lamas {

// One agent's running path cost T(j) and the number of costs in it.
struct PathCost {
  double average = 0.0;
  int samples = 0;
};

using AutomatonPath = std::vector<std::pair<AutomatonId, int>>;  // (automaton, action) visits

// Fig. 1's end-of-episode step for one agent: rewards (beta 0) or penalises (beta
// 1) every visit on `path` as described above and updates `cost`; returns whether
// the path was rewarded.
bool ReinforcePath(ProbabilityTable& table, const AutomatonPath& path, bool reached_goal, int steps,
                   double goal_reward, PathCost& cost, const LinearScheme& scheme);

class AbtahiLearner : public Learner {
 public:
  // Throws UsageError for a bad a, b or max_steps, or a non-positive goal reward.
  AbtahiLearner(GamePtr game, const RunConfig& config, std::uint64_t seed, int run);

  EpisodeMetrics run_episode(int episode) override;
  JointPolicy greedy_policy() const override;
  int greedy_action(StateId s, int agent) const override;
  void hash_table(Sha256& sha) const override { table_.hash_into(sha); }

  const ProbabilityTable& table() const { return table_; }

 private:
  GamePtr game_;
  LinearScheme scheme_;
  EpisodeRunner runner_;
  CounterRng rng_;
  ProbabilityTable table_;
  std::vector<PathCost> costs_;       // per agent
  std::vector<AutomatonPath> paths_;  // per agent, this episode
};

}  // namespace lamas
