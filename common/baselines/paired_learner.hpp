// File: paired_learner.hpp
// Two-player runs where each agent learns with its own rule (Hu & Wellman 2003,
// Tables 11-12; the seed paper's Tables 1-2: Nash-Q vs single-Q, Nash-Q vs Nash-Q,
// single-Q vs single-Q, with possibly different Nash selection rules). Rule names:
//   nash-q           Nash-Q with config.nash_selection
//   nash-q-first     Nash-Q, first equilibrium
//   nash-q-second    Nash-Q, second equilibrium
//   nash-q-best      Nash-Q, best-expected equilibrium
//   nash-bargaining  Nash bargaining Q
//   single-q         single-agent Q-learning
// Both agents share config (alpha, gamma, exploration, start mode) and draw from
// CounterRng(seed, run) keyed by their agent index, so e.g. (nash-q-first,
// nash-q-first) is bit-identical to MakeNashQLearner with selection "first".
//
// Example:
//   auto learner = MakePairedLearner(MakeGG1(), config, /*seed=*/1, /*run=*/0,
//                                    "nash-q-first", "single-q");
#pragma once

#include <memory>
#include <string>

#include "common/baselines/per_agent_learner.hpp"

namespace lamas {

// Agent `agent`'s rule by name; throws UsageError for an unknown name.
std::unique_ptr<AgentRule> MakeAgentRule(const std::string& name, const MarkovGame& game,
                                         const RunConfig& config, std::uint64_t seed, int run,
                                         int agent);

// Throws UsageError unless the game has two agents and both names are known.
std::unique_ptr<Learner> MakePairedLearner(GamePtr game, const RunConfig& config,
                                           std::uint64_t seed, int run,
                                           const std::string& agent1_algo,
                                           const std::string& agent2_algo);

}  // namespace lamas
