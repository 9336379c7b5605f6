// File: policy_io.hpp
// A joint policy as text: a header line naming the game and its hash, then one line
// per non-terminal state: `<state id>\t<state name>\t<action name of agent 1>\t...`.
// Reading checks the game hash and every name, so a policy cannot be judged on the
// wrong game.
#pragma once

#include <string>

#include "common/core/markov_game.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

std::string PolicyToTsv(const MarkovGame& game, const JointPolicy& policy);
// Throws UsageError naming the line on any mismatch.
JointPolicy PolicyFromTsv(const MarkovGame& game, const std::string& text, const std::string& source);

// Every non-terminal state's board with each agent's greedy action, for policy.txt.
std::string PolicyBoards(const MarkovGame& game, const JointPolicy& policy);

}  // namespace lamas
