// File: la_step.hpp
// One synchronous step of the learning-automata algorithms, split into pure pieces
// so that the in-process engine and the networked services (referee, real agents,
// dummy walkers) compute bit-identical updates (design S5, S7).
//
// An *actor* is a group of one agent per real agent standing on one state: actor 0
// is the real agents, actor g + 1 is dummy group g. In step t an actor on state s
// draws agent i's action from u(t, kActionSelection, actor, i) and the transition
// from u(t, kTransition, actor, -1), reading the table as it was at the start of
// the step; its reinforcements are applied at the end of the step.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/automata/probability_table.hpp"
#include "common/automata/reinforcement.hpp"
#include "common/core/counter_rng.hpp"

namespace lamas {

// What the four algorithms switch on (Experiment 1's ablation).
struct LaVariant {
  bool use_entropy = true;  // Eq. (13) with the entropy term (Algorithm 2, proposed)
  bool use_dummies = true;  // stigmergy (Algorithm 1, proposed)
};

struct LaParams {
  LinearScheme scheme;
  EntropyScale entropy{/*K=*/1.0};  // K of Eq. (13) and its denominators; set_K per episode
  LaVariant variant;
  Normalization normalization = Normalization::kImmediate;
  std::array<RewardBounds, kMaxAgents> reward_bounds{};  // the game's, cached off the hot path
};

// Throws UsageError for out-of-range parameters.
LaParams LaParamsFromConfig(const RunConfig& config, LaVariant variant, const MarkovGame& game);

struct ActorMove {
  StateId from = kNoState;
  std::array<int, kMaxAgents> joint{};
  Outcome outcome;
};

struct PendingUpdate {
  AutomatonId automaton = kNoAutomaton;
  int action = 0;
  double beta = 0.0;
};

// Per-automaton reward sums for the cumulative normalisation (design S2).
class RewardHistory {
 public:
  explicit RewardHistory(int num_automata) : sum_(num_automata, 0.0), visits_(num_automata, 0) {}
  // Adds this visit's reward and returns the mean reward per visit so far.
  double add_and_mean(AutomatonId id, double reward) {
    sum_[id] += reward;
    return sum_[id] / static_cast<double>(++visits_[id]);
  }

 private:
  std::vector<double> sum_;
  std::vector<std::int64_t> visits_;
};

// The draws of step `step` for every actor, hoisted out of the loop over actors:
// PlayActor with them is bit-identical to PlayActor with (rng, step).
struct StepDraws {
  StepDraws(const CounterRng& rng, std::uint64_t step, int num_agents);
  std::array<DrawKey, kMaxAgents> action;  // u(step, kActionSelection, actor, i) = action[i].uniform(actor)
  DrawKey transition;                      // u(step, kTransition, actor, -1) = transition.uniform(actor)
};

ActorMove PlayActor(const MarkovGame& game, const ProbabilityTable& table, const StepDraws& draws,
                    int actor, StateId from);
ActorMove PlayActor(const MarkovGame& game, const ProbabilityTable& table, const CounterRng& rng,
                    std::uint64_t step, int actor, StateId from);

// Appends one update per agent of the actor's move. `history` is required for the
// cumulative normalisation and ignored otherwise.
void AppendReinforcements(const MarkovGame& game, const ProbabilityTable& table,
                          const ActorMove& move, const LaParams& params, RewardHistory* history,
                          std::vector<PendingUpdate>& out);

void ApplyUpdates(std::span<const PendingUpdate> updates, const LinearScheme& scheme,
                  ProbabilityTable& table);

}  // namespace lamas
