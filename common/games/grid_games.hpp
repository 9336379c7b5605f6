// File: grid_games.hpp
// The built-in Hu & Wellman grid games, defined by their layouts so that the
// parameterised GridGame and the built-ins cannot drift apart.
// GG1: goals 8 (agent 1) and 6 (agent 2), 57 non-terminal states, 424 tuples.
// GG2: both goals 7, barrier on Up from cells 0 and 2, 56 states, 382 tuples.
#pragma once

#include "common/core/markov_game.hpp"

namespace lamas {

extern const char kGG1Layout[];
extern const char kGG2Layout[];

GamePtr MakeGG1();
// two_way: the Greenwald & Hall variant that also blocks Down into cells 0 and 2.
GamePtr MakeGG2(bool two_way = false);

}  // namespace lamas
