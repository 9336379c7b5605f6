// File: evaluation.hpp
// Judging a learned joint policy on the game's exact model (design S10):
// * discounted value of each agent from a state under the joint policy (gamma 0.99);
// * best-response value of each agent when the others keep their policy;
// * NashConv = sum over agents of (best response - value), >= 0, 0 at a Nash
//   equilibrium (in the space of stationary deterministic policies).
// Values solve V = r + gamma P V exactly on the states reachable from `from`
// (value iteration to 1e-10 for large games).
#pragma once

#include <vector>

#include "common/core/markov_game.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

inline constexpr double kEvaluationGamma = 0.99;

struct PolicyJudgement {
  std::vector<double> value;          // per agent, from `from`
  std::vector<double> best_response;  // per agent, from `from`
  double nash_conv = 0.0;
};

std::vector<double> PolicyValue(const MarkovGame& game, const JointPolicy& policy, StateId from,
                                double gamma = kEvaluationGamma);
double BestResponseValue(const MarkovGame& game, const JointPolicy& policy, int agent,
                         StateId from, double gamma = kEvaluationGamma);
PolicyJudgement JudgePolicy(const MarkovGame& game, const JointPolicy& policy, StateId from,
                            double gamma = kEvaluationGamma);

}  // namespace lamas
