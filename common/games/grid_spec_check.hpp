// File: grid_spec_check.hpp
// Internal to common/games: the one validation of a GridSpec and the grid geometry,
// shared by the GridGame constructor (which reports the cell) and ParseGridLayout
// (which turns the cell or header key into a line number).
//
// Example:
//   if (auto problem = FindGridSpecProblem(spec)) throw UsageError(problem->text);
#pragma once

#include <optional>
#include <string>

#include "common/games/grid_game.hpp"

namespace lamas {

inline constexpr int kMaxGridAgents = 4;
// Caps the joint positions (open cells ^ agents) so that a layout cannot exhaust memory.
inline constexpr long long kMaxGridJointPositions = 1ll << 23;

struct GridSpecProblem {
  std::string text;   // e.g. "agent 1 starts on a wall (cell 3)"
  int cell = -1;      // the offending cell, if any
  std::string field;  // the offending header key, if any
};

std::optional<GridSpecProblem> FindGridSpecProblem(const GridSpec& spec);

// The cell a move leads to, or -1 if it leaves the grid or enters a wall.
int GridNeighbour(const GridSpec& spec, int cell, Move move);

// The probability that a legal move from `from` to `to` arrives (the barrier rule).
double GridMoveSuccess(const GridSpec& spec, int from, int to, Move move);

// The shortest text that parses back to exactly `value`.
std::string FormatGridNumber(double value);

}  // namespace lamas
