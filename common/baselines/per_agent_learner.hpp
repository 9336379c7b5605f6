// File: per_agent_learner.hpp
// Learning is internal to each agent in the Q baselines (Hu & Wellman 2003,
// section 5.3: "two agents might learn different sets of learning algorithm"), so
// a run is one AgentRule per agent composed by PerAgentLearner. Nash-Q vs Nash-Q,
// Nash-Q vs single-Q (the seed paper's Tables 1-2) and single-Q vs single-Q are
// all such compositions.
//
// Every agent observes the full joint action and every agent's reward (the Nash-Q
// assumption; the single-Q rule ignores the others' parts).
//
// Metrics: la_updates sums the table entries each rule wrote; start_entropy is
// agent 1's policy_entropy at game.start_state() (Nash-Q: the entropy in bits of
// its selected equilibrium strategy there; 0 for the pure greedy rules);
// general_entropy is 0 (the Q baselines keep no probability vectors to average).
// hash_table: each agent's tables in agent order (see each rule's hash_table).
//
// Example:
//   std::vector<std::unique_ptr<AgentRule>> rules;
//   rules.push_back(std::make_unique<SingleQAgent>(*game, config, seed, run, 0));
//   rules.push_back(std::make_unique<SingleQAgent>(*game, config, seed, run, 1));
//   PerAgentLearner learner(game, config, seed, run, std::move(rules));
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/baselines/episode_runner.hpp"

namespace lamas {

// One agent's learning rule. Rules keep a reference to the game they were built
// for; the game must outlive them (PerAgentLearner holds it).
class AgentRule {
 public:
  virtual ~AgentRule() = default;
  // The action this agent plays in s at global step `step` (exploration included).
  virtual int choose(StateId s, std::uint64_t step) = 0;
  // Learns from one joint step.
  virtual void observe(const StepView& view) = 0;
  // The learned greedy action in non-terminal s.
  virtual int greedy_action(StateId s) const = 0;
  virtual void hash_table(Sha256& sha) const = 0;
  // Entropy (bits) of the agent's current policy at s.
  virtual double policy_entropy(StateId /*s*/) const { return 0.0; }
  // Table entries written so far.
  std::int64_t updates() const { return updates_; }

 protected:
  std::int64_t updates_ = 0;
};

class PerAgentLearner : public Learner {
 public:
  PerAgentLearner(GamePtr game, const RunConfig& config, std::uint64_t seed, int run,
                  std::vector<std::unique_ptr<AgentRule>> agents);

  EpisodeMetrics run_episode(int episode) override;
  JointPolicy greedy_policy() const override;
  int greedy_action(StateId s, int agent) const override {
    return agents_[agent]->greedy_action(s);
  }
  void hash_table(Sha256& sha) const override;

  const AgentRule& agent(int i) const { return *agents_[i]; }

 private:
  GamePtr game_;
  EpisodeRunner runner_;
  std::vector<std::unique_ptr<AgentRule>> agents_;
};

}  // namespace lamas
