// File: step_rules.hpp
// One lockstep step cut along process lines (design S5, S7), each piece a thin
// wrapper over common/algorithms/la_step.hpp so that the referee, the real
// agents, the walkers and the store compute exactly what LaLearner::step does:
//   referee   EpisodeStart, RealTransition          (actor 0's transition draw)
//   agent i   RealAction, RealUpdate                (actor 0, agent i)
//   walker    DummyUpdates for its groups           (actor g + 1 = dummy group g)
//   store     ExpectedUpdates: which automata step t updates, in LaLearner's order
// The dummy groups' states come from the seed alone (DummyLayout: anchored
// groups never move), so every process knows which groups act in a step.
//
//   DummyLayout layout(spec);
//   const int action = RealAction(spec, replica.table(), tick.step(), tick.old_state(), agent);
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/algorithms/dummy_agents.hpp"
#include "common/algorithms/episode_driver.hpp"
#include "common/algorithms/la_step.hpp"
#include "common/protocol/partition_map.hpp"
#include "common/protocol/run_spec.hpp"
#include "lamas_wire.h"

namespace lamas::protocol {

class DummyLayout {
 public:
  explicit DummyLayout(const RunSpec& spec);
  DummyLayout(const DummyLayout&) = delete;
  DummyLayout& operator=(const DummyLayout&) = delete;

  int num_groups() const { return dummies_.num_groups(); }
  StateId position(int group) const { return dummies_.positions()[group]; }
  // The group standing on `state`, or -1.
  int group_at(StateId state) const { return group_of_state_[state]; }
  // The groups acting in a step whose real agents stand on `old_state`, in
  // LaLearner's order; empty when the step's Tick says dummies do not act.
  const std::vector<int>& acting(StateId old_state, bool dummies_act);
  // Whether `group` is among them (anchored groups: all but the one on `old_state`).
  bool acts(int group, StateId old_state, bool dummies_act) const {
    return dummies_act && position(group) != old_state;
  }

 private:
  CounterRng rng_;
  DummyAgents dummies_;
  std::vector<int> group_of_state_;
  std::vector<int> acting_;
};

// The LA parameters at each episode's K (KByEpisode; Experiment 9 grows K per
// episode), built once per process: a machine keeps one and passes at(episode)
// to the functions below (EntropyScale recomputes only when K changes).
class EpisodeParams {
 public:
  explicit EpisodeParams(const RunSpec& spec) : params_(spec.params()), K_(spec.config) {}
  const LaParams& at(std::uint64_t episode) {
    params_.entropy.set_K(K_.at(episode));
    return params_;
  }

 private:
  LaParams params_;
  KByEpisode K_;
};

// The episode's first state (LaLearner::episode_start): `step` is the global
// step counter when the episode begins.
StateId EpisodeStart(const RunSpec& spec, std::uint64_t step);

// Agent `agent`'s action in `state` at `step`, from `table` as it was at the
// start of the step (PlayActor, actor 0).
int RealAction(const RunSpec& spec, const ProbabilityTable& table, std::uint64_t step,
               StateId state, int agent);

// Agent `agent`'s action at step `next` from the table at version `tick`'s
// step t, i.e. before the store has published version t + 1 (a lockstep agent
// answers Tick(t + 1) as soon as it has Transition(t)): its automaton in
// next.old_state() as step t leaves it. Step t updates each automaton at most
// once (S5): that automaton is the agent's own in tick.old_state() (`own`, its
// reinforcement of step t) when it stayed there, else the one of the dummy
// group on that state when the group acted (computed here, S7), else not
// updated. The same arithmetic as the store's (UpdateSModel), so the same
// action as RealAction on version t + 1. `params`: those of tick's episode.
int RealActionAhead(const RunSpec& spec, const ProbabilityTable& table, const DummyLayout& layout,
                    const LaParams& params, const wire::Tick& tick, const PendingUpdate& own,
                    const wire::Tick& next, int agent);

// The real agents' transition (PlayActor's draw with u(step, kTransition, 0)).
ActorMove RealTransition(const RunSpec& spec, std::uint64_t step, StateId state,
                         std::span<const int> joint);

wire::Transition ToTransition(const RunSpec& spec, std::uint64_t episode, std::uint64_t step,
                              const ActorMove& move);
// Throws UsageError when the sample does not fit the game.
ActorMove FromTransition(const RunSpec& spec, const wire::Transition& transition);

// Agent `agent`'s reinforcement of the real move (AppendReinforcements, entry `agent`).
PendingUpdate RealUpdate(const RunSpec& spec, const ProbabilityTable& table, const LaParams& params,
                         const ActorMove& move, int agent);

// Appends every update of `groups` (dummy group ids) for `step` to `out`.
void DummyUpdates(const RunSpec& spec, const ProbabilityTable& table, const DummyLayout& layout,
                  const LaParams& params, std::uint64_t step, std::span<const int> groups,
                  std::vector<PendingUpdate>& out);

// The automata step t updates, in LaLearner::step's order: the real agents'
// automata in `old_state`, then each acting group's, agent by agent.
void ExpectedUpdates(const ProbabilityTable& table, StateId old_state,
                     std::span<const int> acting, const DummyLayout& layout,
                     std::vector<AutomatonId>& out);

wire::Reinforcement ToWire(const PendingUpdate& update);

// Sorts `updates` by the store partition owning each automaton, keeping their
// order within a partition, and calls emit(partition, first, end) once per
// partition that has any, in partition order (one partition: all at once).
template <class Emit>
void ForEachPartition(const PartitionMap& map, std::vector<PendingUpdate>& updates, Emit&& emit) {
  if (updates.empty()) return;
  if (map.partitions() == 1) {
    emit(0, updates.begin(), updates.end());
    return;
  }
  const auto owner = [&](const PendingUpdate& u) { return map.owner(static_cast<std::uint32_t>(u.automaton)); };
  std::stable_sort(updates.begin(), updates.end(),
                   [&](const PendingUpdate& a, const PendingUpdate& b) { return owner(a) < owner(b); });
  for (auto first = updates.begin(); first != updates.end();) {
    const int p = owner(*first);
    auto end = std::find_if(first, updates.end(), [&](const PendingUpdate& u) { return owner(u) != p; });
    emit(p, first, end);
    first = end;
  }
}

}  // namespace lamas::protocol
