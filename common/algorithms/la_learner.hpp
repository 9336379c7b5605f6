// File: la_learner.hpp
// The four learning-automata algorithms of the seed paper as one Learner with two
// switches (LaVariant):
//   basic      Fig. 6        no entropy, no dummies
//   stigmergy  Algorithm 1   dummies, no entropy (Fig. 7)
//   entropy    Algorithm 2   entropy, no dummies
//   proposed   Fig. 3        entropy and dummies
// Parameters (RunConfig): a, b (S-model scheme, S1), K and K_growth (Eq. 13 and
// Experiment 9), dummy_states and dummy_mode (S6), normalization (S2), start (S8),
// max_steps.
//
// One run's steps can be split over threads (set_step_threads, `lamas train
// --threads-per-run T`): within a step every actor reads the table as it was at
// the start of the step and updates only its own state's automata (design S5),
// so T threads play shares of the dummy groups into their own update buffers,
// wait for each other, and then apply their buffers at once, each to automata
// no other thread touches. Every output is the same to the last bit for every T.
//
// Example:
//   RunConfig config;  // proposed, a = 0.05, b = 0, K = 1, maximum dummies
//   LaLearner learner(LoadGame("gg1"), config, LaVariantByName("proposed"), /*seed=*/1, /*run=*/0);
//   for (int e = 0; e < 1000; ++e) learner.run_episode(e);
//   JointPolicy policy = learner.greedy_policy();
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/algorithms/dummy_agents.hpp"
#include "common/algorithms/episode_driver.hpp"
#include "common/algorithms/la_step.hpp"
#include "common/algorithms/outcome_cache.hpp"
#include "common/algorithms/learner.hpp"
#include "common/core/thread_team.hpp"

namespace lamas {

// The least acting dummy groups per thread for a step to be split: below it
// handing the step to the threads costs more than the work (GG1's 56 groups
// stay on one thread; the open 8x8 grid's 4,031 take two).
inline constexpr int kMinGroupsPerThread = 256;

// nullopt for a name that is not one of the four.
std::optional<LaVariant> LaVariantByName(const std::string& name);

// GreedyPolicy(game, table).action(s, agent) for non-terminal s, alone.
inline int GreedyAction(const ProbabilityTable& table, StateId s, int agent) {
  return GreedyAction(table.probabilities(table.automaton(s, agent)));
}

class LaLearner : public Learner {
 public:
  LaLearner(GamePtr game, const RunConfig& config, LaVariant variant, std::uint64_t seed, int run);
  LaLearner(const LaLearner&) = delete;  // the driver points into it
  LaLearner& operator=(const LaLearner&) = delete;

  EpisodeMetrics run_episode(int episode) override;
  JointPolicy greedy_policy() const override;
  int greedy_action(StateId s, int agent) const override { return GreedyAction(table_, s, agent); }
  void hash_table(Sha256& sha) const override { table_.hash_into(sha); }
  void set_threads_per_run(int threads) override { set_step_threads(threads); }

  // Splits each step over at most `threads` threads (the caller's and
  // threads - 1 of the learner's own), as many as give every thread at least
  // min_groups_per_thread dummy groups; 1 is the one-thread path. Any time
  // between episodes.
  void set_step_threads(int threads, int min_groups_per_thread = kMinGroupsPerThread);
  int step_threads() const { return team_ ? team_->size() : 1; }

  const ProbabilityTable& table() const { return table_; }
  const DummyAgents& dummies() const { return dummies_; }
  std::uint64_t steps_taken() const { return driver_.step(); }
  double current_K() const { return driver_.K(); }

 private:
  // One synchronous step from the driver's state; returns the real agents'
  // move and counts its updates in `updates`. Each entropy is computed when
  // read (ProbabilityTable::update_lazy).
  ActorMove step(std::int64_t& updates);
  // What one thread of a step writes: its actors' updates, and scratch.
  struct Lane {
    std::vector<PendingUpdate> pending;
    std::int64_t unchanged = 0;  // updates proved to change nothing, not queued (play_cached)
    ActorMove move;  // the last move, for games without an OutcomeCache
  };
  // The step with play(draws, actor, from, history, joint, lane): one actor's
  // move (its joint action into `joint`, its updates appended to lane.pending),
  // returning its outcome. On one thread:
  template <class Play>
  ActorMove step(std::int64_t& updates, Play play);
  // On team_: the dummy groups in size() shares, then every lane's updates at
  // once (each entropy refreshed as it is written, so the next step's threads
  // read the table without writing to it).
  template <class Play>
  ActorMove step_on_team(std::int64_t& updates, Play play);
  // play for a game with an OutcomeCache: PlayActor and AppendReinforcements
  // over the cache, the same draws, outcome and signals (but for the L_R-I
  // updates it proves to change nothing, counted in lane.unchanged); returns
  // the outcome index.
  int play_cached(const StepDraws& draws, int actor, StateId from, RewardHistory* history,
                  std::array<int, kMaxAgents>& joint, Lane& lane);

  GamePtr game_;
  RunConfig config_;
  LaParams params_;
  CounterRng rng_;
  ProbabilityTable table_;
  DummyAgents dummies_;
  std::optional<RewardHistory> history_;
  EpisodeDriver driver_;  // the episode loop, shared with the networked referee
  std::optional<OutcomeCache> outcomes_;  // nullopt: a game too large to cache
  bool reward_inaction_ = false;          // L_R-I: an update reads beta only as 1 - beta
  internal::RewardInactionFixedPoint fixed_point_;  // for the reward a: read when reward_inaction_
  // Per cached outcome, what play_cached reads of it and of the table's layout
  // in one place: the next state's first automaton (kNoAutomaton: terminal).
  struct NextOf {
    AutomatonId first = kNoAutomaton;
    std::uint32_t goal_mask = 0;
  };
  std::vector<NextOf> next_of_;
  std::vector<int> acting_;
  std::vector<Lane> lanes_;  // one per thread of a step; lanes_[0] on one thread
  std::unique_ptr<ThreadTeam> team_;  // null: steps on one thread
};

JointPolicy GreedyPolicy(const MarkovGame& game, const ProbabilityTable& table);

}  // namespace lamas
