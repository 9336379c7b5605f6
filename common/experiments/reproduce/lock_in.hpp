// File: lock_in.hpp
// Lock-in of learning automata under L_R-I (beyond the seed paper): with b = 0 a
// penalty never moves an automaton, and Eq. (13) rewards a move into a state whose
// automaton is already certain, so a run can settle on a loop of states (a
// collision bouncing both agents back, or a detour) that no update can leave.
// Detected on the greedy policy from the start state: the rollout (barrier-success
// branch, as in the Nash-path test) revisits a state before any agent reaches its
// goal, and every automaton on that cycle plays its greedy action with
// probability > kLockInCertainty.
//
// Example:
//   const ProbabilityTable* table = AutomataOf(learner);
//   LockIn lock = DetectLockIn(*game, learner.greedy_policy(), table);
//   if (lock.locked) ...
#pragma once

#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/automata/probability_table.hpp"

namespace lamas {

inline constexpr double kLockInCertainty = 0.99;

struct LockIn {
  bool cycles = false;         // the greedy rollout revisits a state before any goal
  bool locked = false;         // ... and the automata on the cycle are certain
  std::vector<StateId> cycle;  // the revisited loop, in rollout order
};

// The automata of a learning-automata learner (the four LA algorithms, Abtahi's);
// nullptr for learners without probability vectors (the Q baselines).
const ProbabilityTable* AutomataOf(const Learner& learner);

// Grid games only (others: no cycle reported). `table` may be nullptr: then only
// `cycles` is judged.
LockIn DetectLockIn(const MarkovGame& game, const JointPolicy& policy,
                    const ProbabilityTable* table);

}  // namespace lamas
