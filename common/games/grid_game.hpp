// File: grid_game.hpp
// Hu & Wellman style grid games (JMLR 2003, section 5.1), parameterised by an ASCII
// layout: width x height cells numbered 0.. from the bottom-left, row by row
// (GG1: 6 7 8 / 3 4 5 / 0 1 2), 2-4 agents with starts and goals, walls, and
// barrier cells. Rules:
// * Actions Left, Right, Down, Up; only moves that stay in the grid and do not
//   enter a wall are legal (local action order is that fixed order, filtered).
// * Agents that try to enter the same non-goal cell are all bounced back to their
//   cells and each gets collision_reward (-1). Swaps are allowed.
// * An agent entering its goal gets goal_reward (100); otherwise step_reward (0).
// * A barrier cell makes an Up move out of it succeed with barrier_probability
//   (0.5); with two_way_barrier, a Down move into it also succeeds only with that
//   probability.
// * The episode ends as soon as any agent stands on its own goal.
// States are the reachable joint positions: no two agents share a non-goal cell.
//
// Layout format (ParseGridLayout): optional `key: value` header lines, then one line
// per row, top row first, cells separated by whitespace. A cell token is `.`
// (empty), `#` (wall), or any combination of: `A`-`D` start of agent 1-4, `a`-`d`
// goal of agent 1-4, `^` barrier. Header keys: goal_reward, collision_reward,
// step_reward, barrier_probability, two_way_barrier (true|false), name.
// Lines starting with `//` are comments. GG2:
//     name: gg2
//     .   ab  .
//     .   .   .
//     A^  .   B^
#pragma once

#include <string>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas {

struct GridSpec {
  std::string name = "grid";
  int width = 0;
  int height = 0;
  int num_agents = 0;
  std::vector<int> starts;           // cell per agent
  std::vector<int> goals;            // cell per agent
  std::vector<bool> walls;           // per cell
  std::vector<bool> barriers;        // per cell
  double goal_reward = 100.0;
  double collision_reward = -1.0;
  double step_reward = 0.0;
  double barrier_probability = 0.5;
  bool two_way_barrier = false;

  int cell(int x, int y) const { return y * width + x; }
  int x_of(int cell) const { return cell % width; }
  int y_of(int cell) const { return cell / width; }
};

// Local-action names in their fixed order.
enum class Move { kLeft = 0, kRight = 1, kDown = 2, kUp = 3 };
const char* MoveName(Move move);

// Throws UsageError naming the line and what is wrong.
GridSpec ParseGridLayout(const std::string& text);
std::string FormatGridLayout(const GridSpec& spec);

class GridGame : public MarkovGame {
 public:
  explicit GridGame(GridSpec spec);  // validates; throws UsageError

  const GridSpec& spec() const { return spec_; }
  // Cell of each agent in state s.
  std::vector<int> positions(StateId s) const;
  // The state with these cells, or kNoState if that joint position is not a state.
  StateId state_of(std::span<const int> cells) const;
  // The legal moves of agent `agent` in state s, in local-action order.
  std::vector<Move> legal_moves(StateId s, int agent) const;

  std::string name() const override;
  int num_agents() const override;
  int num_states() const override;
  StateId start_state() const override;
  bool is_terminal(StateId s) const override;
  int num_actions(StateId s, int agent) const override;
  std::string action_name(StateId s, int agent, int action) const override;
  std::string state_name(StateId s) const override;  // "(0 2)"
  std::string render(StateId s) const override;      // ASCII board, top row first
  std::string render_legend() const override;
  RewardBounds reward_bounds(int agent) const override;
  void outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const override;
  Outcome sample(StateId s, std::span<const int> joint, double u) const override;

 private:
  GridSpec spec_;
  // Implementation detail owned by grid_game.cpp (state enumeration, index maps).
  struct Index;
  std::shared_ptr<const Index> index_;
};

}  // namespace lamas
