// File: nash_q_learner.hpp
// Nash-Q (Hu & Wellman, JMLR 2003, Table 2) for two-player Markov games. Each agent
// i keeps Q^1 and Q^2 over joint actions (its own table and its model of the
// other's) and updates both after every step with the SAME selected equilibrium:
//   Q^j(s, a1, a2) <- (1 - alpha) Q^j(s, a1, a2) + alpha [r^j + gamma NashQ^j(s')],
//   NashQ^j(s') = pi1(s') pi2(s') Q^j(s'),  0 when the step ended the episode,
// where (pi1, pi2) is the selected equilibrium of the bimatrix stage game
// (Q^1(s'), Q^2(s')) over the legal actions at s' (rows: agent 1's actions).
// Selection (config.nash_selection): "first" and "second" in the fixed order of
// AllEquilibria (bimatrix_nash.hpp; "second" is the first when there is only one),
// "best-expected" the equilibrium with the highest expected payoff to the agent
// itself (ties within 1e-9: the higher payoff to the other agent, then the
// earliest; without this, indifferent models in GG1 drift to equilibria that
// leave the other agent 0). alpha and exploration as in q_common.hpp; the
// exploiting action is the greedy one. Greedy action: the agent's action of the
// selected equilibrium at s (argmax of its mixed strategy, ties within 1e-12 to
// the lowest index).
//
// Example:
//   RunConfig config;
//   config.alpha = 0;  config.explore_uniform = true;  config.start = StartMode::kRandom;
//   auto learner = MakeNashQLearner(MakeGG1(), config, /*seed=*/1, /*run=*/0);
//   for (int e = 0; e < 5000; ++e) learner->run_episode(e);
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/baselines/bimatrix_nash.hpp"
#include "common/baselines/per_agent_learner.hpp"
#include "common/baselines/q_common.hpp"

namespace lamas {

enum class NashSelection { kFirst, kSecond, kBestExpected };

// "first" | "second" | "best-expected"; throws UsageError naming --nash-selection.
NashSelection ParseNashSelection(const std::string& name);

BimatrixEquilibrium SelectEquilibrium(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      NashSelection rule, int self);

class NashQAgent : public AgentRule {
 public:
  // Throws UsageError unless the game has two agents.
  NashQAgent(const MarkovGame& game, const RunConfig& config, NashSelection rule,
             std::uint64_t seed, int run, int agent);

  int choose(StateId s, std::uint64_t step) override;
  void observe(const StepView& view) override;
  int greedy_action(StateId s) const override;
  // Q^1 then Q^2, each over state ids ascending, joint actions (a1 slowest).
  void hash_table(Sha256& sha) const override { q_.hash_into(sha); }
  double policy_entropy(StateId s) const override;

  // layer 0: the agent's Q^1 (agent 1's payoffs), layer 1: Q^2.
  double q(int layer, StateId s, int a1, int a2) const;
  // The selected equilibrium of the stage game at non-terminal s.
  const BimatrixEquilibrium& equilibrium(StateId s) const;

 private:
  Eigen::MatrixXd stage_matrix(int layer, StateId s) const;

  const MarkovGame* game_;
  RunConfig config_;
  NashSelection rule_;
  int agent_;
  QTable q_;
  Explorer explorer_;
  // Selected equilibrium per state, dropped when Q(s) changes.
  mutable std::vector<std::optional<BimatrixEquilibrium>> cache_;
};

// Both agents Nash-Q with config.nash_selection.
std::unique_ptr<Learner> MakeNashQLearner(GamePtr game, const RunConfig& config, std::uint64_t seed,
                                          int run);

}  // namespace lamas
