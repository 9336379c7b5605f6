// File: policy_io.hpp
// A joint policy as text: a header line naming the game and its hash, then one line
// per non-terminal state: `<state id>\t<state name>\t<action name of agent 1>\t...`.
// Reading checks the game hash and every name, so a policy cannot be judged on the
// wrong game.
#pragma once

#include <cstddef>
#include <string>

#include "common/core/markov_game.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

std::string PolicyToTsv(const MarkovGame& game, const JointPolicy& policy);
// Throws UsageError naming the line on any mismatch.
JointPolicy PolicyFromTsv(const MarkovGame& game, const std::string& text, const std::string& source);

// The game's legend, then the board of each non-terminal state with each
// agent's greedy action, for policy.txt: the first `max_boards`, then a line
// saying how many more there are.
std::string PolicyBoards(const MarkovGame& game, const JointPolicy& policy,
                         std::size_t max_boards = static_cast<std::size_t>(-1));

}  // namespace lamas
