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

namespace lamas {

// nullopt for a name that is not one of the four.
std::optional<LaVariant> LaVariantByName(const std::string& name);

class LaLearner : public Learner {
 public:
  LaLearner(GamePtr game, const RunConfig& config, LaVariant variant, std::uint64_t seed, int run);
  LaLearner(const LaLearner&) = delete;  // the driver points into it
  LaLearner& operator=(const LaLearner&) = delete;

  EpisodeMetrics run_episode(int episode) override;
  JointPolicy greedy_policy() const override;
  void hash_table(Sha256& sha) const override { table_.hash_into(sha); }

  const ProbabilityTable& table() const { return table_; }
  const DummyAgents& dummies() const { return dummies_; }
  std::uint64_t steps_taken() const { return driver_.step(); }
  double current_K() const { return driver_.K(); }

 private:
  // One synchronous step from the driver's state; returns the real agents'
  // move and counts its updates in `updates`. Each entropy is computed when
  // read (ProbabilityTable::update_lazy).
  ActorMove step(std::int64_t& updates);
  // The step with play(draws, actor, from, history, joint): one actor's move
  // (its joint action into `joint`, its updates appended), returning its outcome.
  template <class Play>
  ActorMove step(std::int64_t& updates, Play play);
  // play for a game with an OutcomeCache: PlayActor and AppendReinforcements
  // over the cache, the same draws, outcome and signals; returns the outcome index.
  int play_cached(const StepDraws& draws, int actor, StateId from, RewardHistory* history,
                  std::array<int, kMaxAgents>& joint);

  GamePtr game_;
  RunConfig config_;
  LaParams params_;
  CounterRng rng_;
  ProbabilityTable table_;
  DummyAgents dummies_;
  std::optional<RewardHistory> history_;
  EpisodeDriver driver_;  // the episode loop, shared with the networked referee
  std::optional<OutcomeCache> outcomes_;  // nullopt: a game too large to cache
  std::vector<PendingUpdate> pending_;
  std::vector<int> acting_;
  ActorMove move_;  // the last move, for games without an OutcomeCache
};

JointPolicy GreedyPolicy(const MarkovGame& game, const ProbabilityTable& table);

}  // namespace lamas
