// Policy value and best response on the reachable part of the game's exact model.
// Both build the finite model seen from `from` once (the states reachable under the
// policy, or under the policy with one agent free), then solve it: a sparse LU for
// models up to kDirectSolveLimit states, Gauss-Seidel value iteration beyond.
#include "common/eval/evaluation.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <string>

#include "common/core/error.hpp"

namespace lamas {
namespace {

// Up to this many reachable states the values are solved exactly with a sparse LU
// of (I - gamma P); beyond it value iteration (Gauss-Seidel sweeps) runs until the
// largest change in a sweep is below kSweepTolerance, which leaves an error of at
// most kSweepTolerance * gamma / (1 - gamma) (1e-8 at gamma 0.99).
constexpr int kDirectSolveLimit = 2000;
constexpr double kSweepTolerance = 1e-10;
// Policy iteration switches an action only for a gain above this (relative) margin,
// so rounding cannot make it cycle between equally good actions.
constexpr double kImprovementMargin = 1e-12;
constexpr int kMaxPolicyIterations = 1000;

struct Edge {
  int next = -1;  // index of a reachable non-terminal state; -1 for a terminal one
  double probability = 0.0;
  std::array<double, kMaxAgents> reward{};
};

// The finite model seen from `from`: the states reachable when every agent follows
// the policy except `deviator` (-1: nobody), who may take any action. Each state
// has one choice per action of the deviator (one choice without a deviator), each
// choice a list of edges. State 0 is `from` unless `from` is terminal (then empty).
class ReachableModel {
 public:
  ReachableModel(const MarkovGame& game, const JointPolicy& policy, StateId from, int deviator) {
    LAMAS_CHECK(
        policy.num_states() == game.num_states() && policy.num_agents() == game.num_agents(),
        "the joint policy does not match the game's states and agents");
    LAMAS_CHECK(from >= 0 && from < game.num_states(),
                "the evaluation start state is out of range");
    LAMAS_CHECK(deviator >= -1 && deviator < game.num_agents(),
                "the deviating agent is out of range");
    std::vector<int> index(static_cast<size_t>(game.num_states()), -1);
    auto index_of = [&](StateId s) {
      if (game.is_terminal(s)) return -1;
      if (index[s] < 0) {
        index[s] = static_cast<int>(states_.size());
        states_.push_back(s);
      }
      return index[s];
    };
    index_of(from);
    std::vector<Outcome> out;
    for (size_t k = 0; k < states_.size(); ++k) {
      const StateId s = states_[k];
      std::array<int, kMaxAgents> joint{};
      for (int i = 0; i < game.num_agents(); ++i) {
        joint[i] = policy.action(s, i);
        LAMAS_CHECK(joint[i] >= 0 && joint[i] < game.num_actions(s, i),
                    "the policy has no legal action for agent " + std::to_string(i + 1) +
                        " in state " + game.state_name(s));
      }
      const int own = deviator < 0 ? 0 : joint[deviator];
      const int choices = deviator < 0 ? 1 : game.num_actions(s, deviator);
      policy_choice_.push_back(own);
      choice_begin_.push_back(static_cast<int>(edge_begin_.size()));
      for (int c = 0; c < choices; ++c) {
        if (deviator >= 0) joint[deviator] = c;
        edge_begin_.push_back(static_cast<int>(edges_.size()));
        game.outcomes(s, std::span<const int>(joint.data(), game.num_agents()), out);
        for (const Outcome& o : out) edges_.push_back({index_of(o.next), o.probability, o.reward});
      }
    }
    choice_begin_.push_back(static_cast<int>(edge_begin_.size()));
    edge_begin_.push_back(static_cast<int>(edges_.size()));
  }

  int size() const { return static_cast<int>(states_.size()); }
  int num_choices(int k) const { return choice_begin_[k + 1] - choice_begin_[k]; }
  int policy_choice(int k) const { return policy_choice_[k]; }
  std::span<const Edge> edges(int k, int choice) const {
    const int c = choice_begin_[k] + choice;
    return {edges_.data() + edge_begin_[c],
            static_cast<size_t>(edge_begin_[c + 1] - edge_begin_[c])};
  }

 private:
  std::vector<StateId> states_;
  std::vector<int> policy_choice_;
  std::vector<int> choice_begin_;  // per state, into edge_begin_ (one extra at the end)
  std::vector<int> edge_begin_;    // per choice, into edges_ (one extra at the end)
  std::vector<Edge> edges_;
};

// Expected reward of `agent` plus the discounted value of the next state.
double ChoiceValue(std::span<const Edge> edges, int agent, const Eigen::MatrixXd& value, int column,
                   double gamma) {
  double q = 0.0;
  for (const Edge& e : edges) {
    q += e.probability * (e.reward[agent] + (e.next < 0 ? 0.0 : gamma * value(e.next, column)));
  }
  return q;
}

// The values (one column per listed agent) of taking choice[k] in every state k.
Eigen::MatrixXd EvaluateChoices(const ReachableModel& model, const std::vector<int>& choice,
                                const std::vector<int>& agents, double gamma) {
  const int m = model.size();
  const int columns = static_cast<int>(agents.size());
  Eigen::MatrixXd value = Eigen::MatrixXd::Zero(m, columns);
  if (m == 0) return value;
  if (m > kDirectSolveLimit) {
    for (double change = kSweepTolerance; change >= kSweepTolerance;) {
      change = 0.0;
      for (int k = 0; k < m; ++k) {
        for (int j = 0; j < columns; ++j) {
          const double v = ChoiceValue(model.edges(k, choice[k]), agents[j], value, j, gamma);
          change = std::max(change, std::abs(v - value(k, j)));
          value(k, j) = v;
        }
      }
    }
    return value;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd reward = Eigen::MatrixXd::Zero(m, columns);
  for (int k = 0; k < m; ++k) {
    entries.emplace_back(k, k, 1.0);
    for (const Edge& e : model.edges(k, choice[k])) {
      if (e.next >= 0) entries.emplace_back(k, e.next, -gamma * e.probability);
      for (int j = 0; j < columns; ++j) reward(k, j) += e.probability * e.reward[agents[j]];
    }
  }
  Eigen::SparseMatrix<double> system(m, m);
  system.setFromTriplets(entries.begin(), entries.end());  // sums repeated next states
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(system);
  LAMAS_CHECK(lu.info() == Eigen::Success, "the policy-evaluation system is singular");
  value = lu.solve(reward);
  return value;
}

void CheckGamma(double gamma) {
  LAMAS_CHECK(gamma >= 0.0 && gamma < 1.0, "the evaluation discount must be in [0, 1)");
}

// Value iteration from the policy's own values never decreases them, so the
// result is at least the policy value (up to the solver's rounding).
double ImproveBySweeps(const ReachableModel& model, int agent, Eigen::MatrixXd& value,
                       double gamma) {
  for (double change = kSweepTolerance; change >= kSweepTolerance;) {
    change = 0.0;
    for (int k = 0; k < model.size(); ++k) {
      double best = value(k, 0);
      for (int c = 0; c < model.num_choices(k); ++c) {
        best = std::max(best, ChoiceValue(model.edges(k, c), agent, value, 0, gamma));
      }
      change = std::max(change, best - value(k, 0));
      value(k, 0) = best;
    }
  }
  return value(0, 0);
}

// Policy iteration started from the policy itself: every round is a greedy
// improvement with an exact solve, so the values rise monotonically.
double ImproveByPolicyIteration(const ReachableModel& model, int agent, std::vector<int>& choice,
                                Eigen::MatrixXd& value, double gamma) {
  for (int round = 0; round < kMaxPolicyIterations; ++round) {
    bool changed = false;
    for (int k = 0; k < model.size(); ++k) {
      double best = ChoiceValue(model.edges(k, choice[k]), agent, value, 0, gamma);
      for (int c = 0; c < model.num_choices(k); ++c) {
        const double q = ChoiceValue(model.edges(k, c), agent, value, 0, gamma);
        if (q > best + kImprovementMargin * (1.0 + std::abs(best))) {
          best = q;
          choice[k] = c;
          changed = true;
        }
      }
    }
    if (!changed) return value(0, 0);
    value = EvaluateChoices(model, choice, {agent}, gamma);
  }
  LAMAS_CHECK(false, "policy iteration did not converge");
  return value(0, 0);
}

}  // namespace

std::vector<double> PolicyValue(const MarkovGame& game, const JointPolicy& policy, StateId from,
                                double gamma) {
  CheckGamma(gamma);
  const ReachableModel model(game, policy, from, -1);
  std::vector<double> result(static_cast<size_t>(game.num_agents()), 0.0);
  if (model.size() == 0) return result;
  std::vector<int> agents(result.size());
  for (size_t i = 0; i < agents.size(); ++i) agents[i] = static_cast<int>(i);
  const Eigen::MatrixXd value =
      EvaluateChoices(model, std::vector<int>(model.size(), 0), agents, gamma);
  for (size_t i = 0; i < result.size(); ++i) result[i] = value(0, static_cast<int>(i));
  return result;
}

double BestResponseValue(const MarkovGame& game, const JointPolicy& policy, int agent, StateId from,
                         double gamma) {
  CheckGamma(gamma);
  LAMAS_CHECK(agent >= 0 && agent < game.num_agents(), "the best-responding agent is out of range");
  const ReachableModel model(game, policy, from, agent);
  if (model.size() == 0) return 0.0;
  std::vector<int> choice(static_cast<size_t>(model.size()));
  for (int k = 0; k < model.size(); ++k) choice[k] = model.policy_choice(k);
  Eigen::MatrixXd value = EvaluateChoices(model, choice, {agent}, gamma);
  const double own = value(0, 0);
  const double best = model.size() > kDirectSolveLimit
                          ? ImproveBySweeps(model, agent, value, gamma)
                          : ImproveByPolicyIteration(model, agent, choice, value, gamma);
  return std::max(best, own);
}

PolicyJudgement JudgePolicy(const MarkovGame& game, const JointPolicy& policy, StateId from,
                            double gamma) {
  PolicyJudgement judgement;
  judgement.value = PolicyValue(game, policy, from, gamma);
  for (int i = 0; i < game.num_agents(); ++i) {
    // The two values come from different (equally exact) systems; rounding must not
    // make a best response look worse than the policy.
    const double best =
        std::max(BestResponseValue(game, policy, i, from, gamma), judgement.value[i]);
    judgement.best_response.push_back(best);
    judgement.nash_conv += best - judgement.value[i];
  }
  judgement.nash_conv = std::max(judgement.nash_conv, 0.0);
  return judgement;
}

}  // namespace lamas
