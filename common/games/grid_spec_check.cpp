#include "common/games/grid_spec_check.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace lamas {
namespace {

GridSpecProblem Problem(std::string text, int cell = -1, std::string field = "") {
  return GridSpecProblem{std::move(text), cell, std::move(field)};
}

std::string Agent(int i) { return "agent " + std::to_string(i + 1); }
std::string Cell(int c) { return " (cell " + std::to_string(c) + ")"; }

constexpr Move kAllMoves[] = {Move::kLeft, Move::kRight, Move::kDown, Move::kUp};

std::optional<GridSpecProblem> FindCellProblem(const GridSpec& spec) {
  const int n = spec.num_agents;
  for (int i = 0; i < n; ++i) {
    const int start = spec.starts[i], goal = spec.goals[i];
    if (spec.walls[start]) return Problem(Agent(i) + " starts on a wall" + Cell(start), start);
    if (spec.walls[goal]) return Problem(Agent(i) + "'s goal is on a wall" + Cell(goal), goal);
    if (start == goal) return Problem(Agent(i) + " starts on its own goal" + Cell(start), start);
    for (int j = 0; j < i; ++j) {
      if (spec.starts[j] == start) {
        return Problem(Agent(j) + " and " + Agent(i) + " start on the same cell" + Cell(start),
                               start);
      }
    }
  }
  long long open = 0;
  for (int c = 0; c < spec.width * spec.height; ++c) {
    if (spec.walls[c]) {
      if (spec.barriers[c]) return Problem("a barrier on a wall" + Cell(c), c);
      continue;
    }
    ++open;
    if (std::none_of(std::begin(kAllMoves), std::end(kAllMoves),
                     [&](Move m) { return GridNeighbour(spec, c, m) >= 0; })) {
      return Problem("an open cell with no legal move" + Cell(c), c);
    }
  }
  long long joint = 1;
  for (int i = 0; i < n && joint <= kMaxGridJointPositions; ++i) joint *= open;
  if (joint > kMaxGridJointPositions) {
    return Problem("more than " + std::to_string(kMaxGridJointPositions) +
                           " joint positions (open cells ^ agents)");
  }
  return std::nullopt;
}

std::optional<GridSpecProblem> FindValueProblem(const GridSpec& spec) {
  if (spec.name.empty() || std::any_of(spec.name.begin(), spec.name.end(),
                                       [](unsigned char ch) { return std::isspace(ch); })) {
    return Problem("name must be non-empty and without spaces", -1, "name");
  }
  const double p = spec.barrier_probability;
  if (!(p > 0.0 && p <= 1.0)) {
    return Problem("barrier_probability must be in (0, 1], got " + FormatGridNumber(p), -1,
                           "barrier_probability");
  }
  const std::pair<const char*, double> rewards[] = {{"goal_reward", spec.goal_reward},
                                                    {"collision_reward", spec.collision_reward},
                                                    {"step_reward", spec.step_reward}};
  for (const auto& [key, value] : rewards) {
    if (!std::isfinite(value)) return Problem(std::string(key) + " must be finite", -1, key);
  }
  if (spec.goal_reward == spec.collision_reward && spec.goal_reward == spec.step_reward) {
    return Problem("goal_reward, collision_reward and step_reward are all equal, so rewards "
                           "cannot be normalised", -1, "goal_reward");
  }
  return std::nullopt;
}

}  // namespace

std::optional<GridSpecProblem> FindGridSpecProblem(const GridSpec& spec) {
  if (auto problem = FindValueProblem(spec)) return problem;
  const int n = spec.num_agents;
  if (n < 2 || n > kMaxGridAgents) {
    return Problem(std::to_string(n) + (n == 1 ? " agent" : " agents") +
                           "; a grid game needs 2 to " +
                           std::to_string(kMaxGridAgents));
  }
  if (spec.width < 1 || spec.height < 1 || spec.width > 65535 / spec.height) {
    return Problem("the grid must have 1 to 65535 cells, got " + std::to_string(spec.width) +
                           " x " + std::to_string(spec.height));
  }
  const std::size_t cells = std::size_t(spec.width) * spec.height;
  if (spec.starts.size() != std::size_t(n) || spec.goals.size() != std::size_t(n) ||
      spec.walls.size() != cells || spec.barriers.size() != cells) {
    return Problem("starts and goals need one cell per agent, walls and barriers one flag "
                           "per cell");
  }
  for (int i = 0; i < n; ++i) {
    for (int c : {spec.starts[i], spec.goals[i]}) {
      if (c < 0 || std::size_t(c) >= cells) {
        return Problem(Agent(i) + "'s start or goal is outside the grid" + Cell(c));
      }
    }
  }
  return FindCellProblem(spec);
}

int GridNeighbour(const GridSpec& spec, int cell, Move move) {
  int x = spec.x_of(cell), y = spec.y_of(cell);
  switch (move) {
    case Move::kLeft: --x; break;
    case Move::kRight: ++x; break;
    case Move::kDown: --y; break;
    case Move::kUp: ++y; break;
  }
  if (x < 0 || x >= spec.width || y < 0 || y >= spec.height) return -1;
  const int next = spec.cell(x, y);
  return spec.walls[next] ? -1 : next;
}

double GridMoveSuccess(const GridSpec& spec, int from, int to, Move move) {
  if (move == Move::kUp && spec.barriers[from]) return spec.barrier_probability;
  if (move == Move::kDown && spec.two_way_barrier && spec.barriers[to]) return spec.barrier_probability;
  return 1.0;
}

std::string FormatGridNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace lamas
