// File: s_model.hpp
// The S-model linear update of a variable-structure learning automaton (seed
// paper Eq. 7; design S1). beta in [0, 1] is the environment's response: 0 is
// favourable, 1 unfavourable. For the chosen action i of r actions:
//   p_i += a(1 - beta)(1 - p_i) - b beta p_i
//   p_j += -a(1 - beta) p_j + b beta (1/(r - 1) - p_j)      for j != i
// Schemes: L_R-I (b = 0), L_R-P (b = a), L_R-eP (b = eps a).
// Contract: after every update the vector is finite, in [0, 1] and sums to 1
// (it is renormalised to stop rounding drift).
//
// Example:
//   LinearScheme lri = LinearScheme::RewardInaction(/*a=*/0.05);
//   UpdateSModel(probabilities, /*chosen=*/2, /*beta=*/0.3, lri);
#pragma once

#include <span>
#include <string>

namespace lamas {

struct LinearScheme {
  double a = 0.05;  // reward parameter, (0, 1]
  double b = 0.0;   // penalty parameter, [0, 1]

  static LinearScheme RewardInaction(double a) { return {a, 0.0}; }
  static LinearScheme RewardPenalty(double a) { return {a, a}; }
  static LinearScheme RewardEpsilonPenalty(double a, double epsilon) { return {a, epsilon * a}; }

  // "L_R-I", "L_R-P", "L_R-eP" or "linear(a, b)".
  std::string name() const;
};

// Throws UsageError naming the parameter when a or b is out of range.
void ValidateScheme(const LinearScheme& scheme);

void UpdateSModel(std::span<double> p, int chosen, double beta, const LinearScheme& scheme);

// Index of the first action whose cumulative probability exceeds u in [0, 1).
int SelectAction(std::span<const double> p, double u);

// Greedy action (design S10): argmax, ties to the lowest index.
int GreedyAction(std::span<const double> p);

}  // namespace lamas
