// File: markov_game.hpp
// The Markov-game interface every algorithm sees (Definition 2 of the seed paper):
// n agents, finite states, legal actions per (state, agent), stochastic transitions
// with a reward per agent, goal flags, terminal states, a start state and declared
// reward bounds. A game is immutable once built and is shared as
// std::shared_ptr<const MarkovGame>; algorithms keep their own mutable state.
//
// Conventions:
// * States are dense ids 0..num_states()-1. Terminal states have no actions.
// * Actions are local indices 0..num_actions(s, i)-1 into agent i's legal actions
//   in state s, in a fixed game-defined order; action_name() names them.
// * A joint action is one local action per agent.
//
// Example:
//   std::shared_ptr<const MarkovGame> game = LoadGame("gg1");
//   std::vector<Outcome> out;
//   const int joint[] = {0, 1};
//   game->outcomes(game->start_state(), joint, out);  // probabilities sum to 1
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lamas {

using StateId = std::int32_t;
inline constexpr StateId kNoState = -1;
inline constexpr int kMaxAgents = 8;

struct RewardBounds {
  double min = 0.0;
  double max = 1.0;
};

// One possible result of a joint action in a state.
struct Outcome {
  double probability = 0.0;
  StateId next = kNoState;
  std::array<double, kMaxAgents> reward{};
  std::uint32_t goal_mask = 0;  // bit i set: agent i reached its own goal in `next`
  bool collision = false;       // the joint action made agents collide (a metric only)

  bool reached_goal(int agent) const { return (goal_mask >> agent) & 1u; }
};

class MarkovGame {
 public:
  virtual ~MarkovGame() = default;

  virtual std::string name() const = 0;
  virtual int num_agents() const = 0;
  virtual int num_states() const = 0;
  virtual StateId start_state() const = 0;
  virtual bool is_terminal(StateId s) const = 0;
  // 0 for terminal states, >= 1 otherwise.
  virtual int num_actions(StateId s, int agent) const = 0;
  virtual std::string action_name(StateId s, int agent, int action) const = 0;
  // A short label, e.g. "(0 2)" for a grid state.
  virtual std::string state_name(StateId s) const = 0;
  // A human-readable picture of the state (an ASCII board for grid games).
  virtual std::string render(StateId s) const { return state_name(s); }
  // What render()'s symbols mean, one or more lines ("" when it is plain text).
  virtual std::string render_legend() const { return ""; }
  virtual RewardBounds reward_bounds(int agent) const = 0;

  // Replaces `out` with every outcome of `joint` in non-terminal `s`; the
  // probabilities are positive and sum to 1.
  virtual void outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const = 0;

  // One outcome drawn with the uniform number u in [0, 1): the first outcome whose
  // cumulative probability exceeds u. Games override this for speed only; the
  // result must equal the default.
  virtual Outcome sample(StateId s, std::span<const int> joint, double u) const;

  // The states an offline episode may start from (design S8). Default: every
  // non-terminal state.
  virtual std::vector<StateId> random_start_states() const;
};

using GamePtr = std::shared_ptr<const MarkovGame>;

// Non-terminal states in increasing id order: the states that hold automata.
std::vector<StateId> NonTerminalStates(const MarkovGame& game);

// Number of (state, joint action) tuples over non-terminal states, i.e. the sum of
// the products of the agents' action counts (424 for GG1).
std::int64_t CountStateActionTuples(const MarkovGame& game);

// Calls f(joint) for every joint action of non-terminal `s` in lexicographic order
// (agent 0 slowest).
template <typename F>
void ForEachJointAction(const MarkovGame& game, StateId s, F&& f) {
  const int n = game.num_agents();
  std::array<int, kMaxAgents> joint{};
  std::array<int, kMaxAgents> size{};
  for (int i = 0; i < n; ++i) size[i] = game.num_actions(s, i);
  while (true) {
    f(std::span<const int>(joint.data(), n));
    int i = n - 1;
    while (i >= 0 && ++joint[i] == size[i]) joint[i--] = 0;
    if (i < 0) return;
  }
}

}  // namespace lamas
