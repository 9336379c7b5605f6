// Hu & Wellman's Nash-path test on grid games, judged on one deterministic rollout:
// the branch in which every barrier move succeeds (any branch where one fails
// delays that agent, so it could not pass anyway). Other games fall back on
// NashConv from the start state.
#include "common/eval/nash_path.hpp"

#include <algorithm>
#include <deque>
#include <sstream>

#include "common/core/error.hpp"
#include "common/eval/evaluation.hpp"
#include "common/games/grid_game.hpp"

namespace lamas {
namespace {

constexpr int kRolloutSteps = 100;
constexpr double kNashConvTolerance = 1e-9;
// A non-grid listing stops here so a report stays readable on large games.
constexpr int kMaxListedStates = 200;

int PolicyAction(const MarkovGame& game, const JointPolicy& policy, StateId s, int agent) {
  LAMAS_CHECK(policy.num_states() == game.num_states() && policy.num_agents() == game.num_agents(),
              "the joint policy does not match the game's states and agents");
  const int a = policy.action(s, agent);
  LAMAS_CHECK(a >= 0 && a < game.num_actions(s, agent),
              "the policy has no legal action for agent " + std::to_string(agent + 1) +
                  " in state " + game.state_name(s));
  return a;
}

// A move along a barrier edge: the only stochastic moves of a grid game.
bool IsBarrierMove(const GridSpec& spec, int cell, Move move) {
  if (move == Move::kUp) return spec.barriers[cell];
  if (move == Move::kDown && spec.two_way_barrier) {
    return cell >= spec.width && spec.barriers[cell - spec.width];
  }
  return false;
}

// Shortest number of moves from each agent's start to its goal, ignoring the other
// agents and barrier failures (-1 when the goal cannot be reached).
std::vector<int> ShortestDistances(const GridSpec& spec) {
  std::vector<int> result;
  for (int i = 0; i < spec.num_agents; ++i) {
    std::vector<int> distance(spec.walls.size(), -1);
    std::deque<int> queue{spec.starts[i]};
    distance[spec.starts[i]] = 0;
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      const int x = spec.x_of(c);
      const int y = spec.y_of(c);
      const int neighbours[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& [nx, ny] : neighbours) {
        if (nx < 0 || ny < 0 || nx >= spec.width || ny >= spec.height) continue;
        const int n = spec.cell(nx, ny);
        if (spec.walls[n] || distance[n] >= 0) continue;
        distance[n] = distance[c] + 1;
        queue.push_back(n);
      }
    }
    result.push_back(distance[spec.goals[i]]);
  }
  return result;
}

struct Rollout {
  std::vector<StateId> states;                  // where the policy was read, in order
  std::vector<std::vector<int>> cells;          // per agent, from the start cell
  std::vector<std::vector<std::string>> moves;  // per agent, action names in order
  std::vector<bool> crossed_barrier;            // per agent
  bool collision = false;
  bool ended = false;  // reached a terminal state
  int steps = 0;
};

// Follows the policy from the start; at a stochastic step it takes the outcome in
// which the most barrier moves succeed (all of them, when that outcome exists).
Rollout RollOut(const GridGame& game, const JointPolicy& policy, int max_steps) {
  const GridSpec& spec = game.spec();
  const int n = game.num_agents();
  Rollout r;
  r.moves.resize(n);
  r.crossed_barrier.assign(n, false);
  StateId s = game.start_state();
  std::vector<int> at = game.positions(s);
  for (int c : at) r.cells.push_back({c});
  std::vector<Outcome> out;
  while (!game.is_terminal(s) && r.steps < max_steps) {
    r.states.push_back(s);
    std::vector<bool> attempted(n, false);
    for (int i = 0; i < n; ++i) {
      const int a = PolicyAction(game, policy, s, i);
      attempted[i] = IsBarrierMove(spec, at[i], game.legal_moves(s, i)[a]);
      r.moves[i].push_back(game.action_name(s, i, a));
    }
    game.outcomes(s, policy.joint(s), out);
    int best_successes = -1;
    const Outcome* chosen = nullptr;
    std::vector<int> chosen_cells;
    for (const Outcome& o : out) {
      std::vector<int> next = game.positions(o.next);
      int successes = 0;
      for (int i = 0; i < n; ++i) successes += attempted[i] && next[i] != at[i];
      if (successes > best_successes) {
        best_successes = successes;
        chosen = &o;
        chosen_cells = std::move(next);
      }
    }
    for (int i = 0; i < n; ++i) {
      if (attempted[i] && chosen_cells[i] != at[i]) r.crossed_barrier[i] = true;
      r.cells[i].push_back(chosen_cells[i]);
    }
    r.collision = r.collision || chosen->collision;
    s = chosen->next;
    at = std::move(chosen_cells);
    ++r.steps;
  }
  r.ended = game.is_terminal(s);
  return r;
}

// Hu & Wellman's test on the barrier-success branch. When the agents' shortest
// distances differ, the episode ends with the nearest agents' arrival, so only they
// must be on their goals then (for GG1/GG2 all distances are equal).
// `read` (if given) receives the states whose actions the verdict depends on.
bool FollowsGridNashPath(const GridGame& game, const JointPolicy& policy,
                         std::vector<StateId>* read = nullptr) {
  const GridSpec& spec = game.spec();
  const std::vector<int> distance = ShortestDistances(spec);
  if (std::count(distance.begin(), distance.end(), -1) > 0) return false;
  const int arrival = *std::min_element(distance.begin(), distance.end());
  const Rollout r = RollOut(game, policy, kRolloutSteps);
  if (read != nullptr) *read = r.states;
  if (r.collision || !r.ended || r.steps != arrival) return false;
  for (int i = 0; i < spec.num_agents; ++i) {
    if (distance[i] == arrival && r.cells[i].back() != spec.goals[i]) return false;
  }
  const bool has_barrier =
      std::find(spec.barriers.begin(), spec.barriers.end(), true) != spec.barriers.end();
  if (!has_barrier) return true;
  // GG2: one agent takes the centre, every other one goes through a barrier.
  return std::count(r.crossed_barrier.begin(), r.crossed_barrier.end(), false) == 1;
}

std::string RenderGrid(const GridGame& game, const JointPolicy& policy) {
  const GridSpec& spec = game.spec();
  const Rollout r = RollOut(game, policy, kRolloutSteps);
  // Each cell lists the agents in the order they first step on it, then goals.
  std::vector<std::string> token(spec.walls.size());
  for (int t = 0; t <= r.steps; ++t) {
    for (int i = 0; i < spec.num_agents; ++i) {
      const char digit = static_cast<char>('1' + i);
      std::string& cell = token[r.cells[i][t]];
      if (cell.find(digit) == std::string::npos) cell.push_back(digit);
    }
  }
  for (int i = 0; i < spec.num_agents; ++i) {
    token[spec.goals[i]].push_back(static_cast<char>('a' + i));
  }
  size_t width = 1;
  for (size_t c = 0; c < token.size(); ++c) {
    if (spec.barriers[c]) token[c].push_back('^');
    if (spec.walls[c] || token[c].empty()) token[c].assign(1, spec.walls[c] ? '#' : '.');
    width = std::max(width, token[c].size());
  }
  std::ostringstream text;
  for (int y = spec.height - 1; y >= 0; --y) {
    for (int x = 0; x < spec.width; ++x) {
      const std::string& cell = token[spec.cell(x, y)];
      text << cell;
      if (x + 1 < spec.width) text << std::string(width + 1 - cell.size(), ' ');
    }
    text << '\n';
  }
  for (int i = 0; i < spec.num_agents; ++i) {
    text << "agent " << i + 1 << ':';
    for (const std::string& m : r.moves[i]) text << ' ' << m;
    text << '\n';
  }
  return text.str();
}

std::string RenderStates(const MarkovGame& game, const JointPolicy& policy) {
  std::vector<bool> seen(static_cast<size_t>(game.num_states()), false);
  std::deque<StateId> queue{game.start_state()};
  seen[game.start_state()] = true;
  std::ostringstream text;
  std::vector<Outcome> out;
  int listed = 0;
  for (; !queue.empty(); queue.pop_front()) {
    const StateId s = queue.front();
    if (game.is_terminal(s)) continue;
    if (listed++ == kMaxListedStates) {
      text << "... (more states)\n";
      break;
    }
    text << game.state_name(s) << ':';
    for (int i = 0; i < game.num_agents(); ++i) {
      const int a = PolicyAction(game, policy, s, i);
      text << ' ' << game.action_name(s, i, a);
    }
    text << '\n';
    game.outcomes(s, policy.joint(s), out);
    for (const Outcome& o : out) {
      if (!seen[o.next]) {
        seen[o.next] = true;
        queue.push_back(o.next);
      }
    }
  }
  return text.str();
}

// FollowsNashPath, `grid` the game as a grid game (null: not one); on a grid
// `read` (if given) receives the states the verdict depends on.
bool Judge(const MarkovGame& game, const GridGame* grid, const JointPolicy& policy,
           std::vector<StateId>* read) {
  if (grid != nullptr) return FollowsGridNashPath(*grid, policy, read);
  return JudgePolicy(game, policy, game.start_state()).nash_conv <= kNashConvTolerance;
}

}  // namespace

bool FollowsNashPath(const MarkovGame& game, const JointPolicy& policy) {
  return Judge(game, dynamic_cast<const GridGame*>(&game), policy, nullptr);
}

NashPathJudge::NashPathJudge(const MarkovGame& game)
    : game_(&game), grid_(dynamic_cast<const GridGame*>(&game)) {}

bool NashPathJudge::follows(const JointPolicy& policy) {
  const auto action = [&policy](StateId s, int agent) { return policy.action(s, agent); };
  if (judged_ > 0 && (grid_ != nullptr ? unchanged(action) : policy == last_)) return verdict_;
  return judge(policy);
}

bool NashPathJudge::follows(const PolicyLookup& lookup, const std::function<JointPolicy()>& build) {
  if (grid_ == nullptr) return follows(build());
  return judged_ > 0 && unchanged(lookup) ? verdict_ : judge(build());
}

bool NashPathJudge::unchanged(const PolicyLookup& lookup) const {
  for (StateId s : read_) {
    for (int i = 0; i < game_->num_agents(); ++i) {
      if (lookup(s, i) != last_.action(s, i)) return false;
    }
  }
  return true;
}

bool NashPathJudge::judge(const JointPolicy& policy) {
  read_.clear();
  verdict_ = Judge(*game_, grid_, policy, &read_);
  last_ = policy;
  ++judged_;
  return verdict_;
}

std::vector<std::vector<int>> PolicyPaths(const MarkovGame& game, const JointPolicy& policy,
                                          int max_steps) {
  const auto* grid = dynamic_cast<const GridGame*>(&game);
  LAMAS_CHECK(grid != nullptr, "PolicyPaths needs a grid game");
  return RollOut(*grid, policy, max_steps).cells;
}

std::string RenderPolicyLegend(const MarkovGame& game) {
  const auto* grid = dynamic_cast<const GridGame*>(&game);
  if (grid == nullptr) return "";
  const GridSpec& spec = grid->spec();
  std::string text =
      "legend: a digit is an agent whose greedy path from the start steps on the cell (in the order they first "
      "do); a letter is that agent's goal (a is agent 1's)";
  if (std::count(spec.walls.begin(), spec.walls.end(), true) > 0) text += "; # wall";
  if (std::count(spec.barriers.begin(), spec.barriers.end(), true) > 0) text += "; ^ barrier";
  return text + "; . off every path\n";
}

std::string RenderPolicy(const MarkovGame& game, const JointPolicy& policy) {
  if (const auto* grid = dynamic_cast<const GridGame*>(&game)) return RenderGrid(*grid, policy);
  return RenderStates(game, policy);
}

}  // namespace lamas
