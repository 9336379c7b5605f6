// GridGame: state enumeration, the move and collision rules, and the fast sampler.
//
// Collision rule, exact for Hu & Wellman's two agents and extended to 3-4:
// 1. Barrier draws come first: a failed move leaves the agent targeting its own cell.
// 2. Agents whose targets coincide collide unless that cell is the goal of one of
//    them; colliding agents bounce back to their cells and get collision_reward.
// 3. A bounced agent blocks its cell: an agent whose target is that cell collides
//    with it (both get collision_reward, the mover bounces), unless the cell is a
//    goal of one of the agents on it. Step 3 repeats until nothing changes.
// Swaps and rotations are allowed. With two agents step 3 never fires, because
// two agents only bounce when they target the same cell. Agents therefore share a
// cell only on a goal of one of them, so such a state is always terminal.
#include "common/games/grid_game.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <set>
#include <unordered_map>

#include "common/core/error.hpp"
#include "common/games/grid_spec_check.hpp"

namespace lamas {
namespace {

constexpr std::int64_t kMaxDenseCodes = std::int64_t{1} << 24;
constexpr int kNumMoves = 4;
constexpr Move kMoves[kNumMoves] = {Move::kLeft, Move::kRight, Move::kDown, Move::kUp};

using Cells = std::array<int, kMaxGridAgents>;

// Outcomes with the same next state but different rewards stay apart; the order
// (next, collision, rewards) makes the list canonical.
bool OutcomeLess(const Outcome& a, const Outcome& b) {
  if (a.next != b.next) return a.next < b.next;
  if (a.collision != b.collision) return b.collision;
  return a.reward < b.reward;
}

bool SameOutcome(const Outcome& a, const Outcome& b) {
  return a.next == b.next && a.collision == b.collision && a.reward == b.reward;
}

// The merged, ordered outcomes of a joint action with barrier moves, on the stack.
template <std::size_t kCapacity>
struct OutcomeSet {
  std::array<Outcome, kCapacity> item;
  int size = 0;

  void add(const Outcome& o) {
    int pos = 0;
    while (pos < size && OutcomeLess(item[pos], o)) ++pos;
    if (pos < size && SameOutcome(item[pos], o)) {
      item[pos].probability += o.probability;
      return;
    }
    std::copy_backward(item.begin() + pos, item.begin() + size, item.begin() + size + 1);
    item[pos] = o;
    ++size;
  }
};

// Calls f with an empty OutcomeSet big enough for 2^(barrier movers) outcomes; the
// common case of one or two barrier movers avoids clearing sixteen slots.
template <typename F>
decltype(auto) WithOutcomeSet(unsigned random, F&& f) {
  if (std::popcount(random) <= 2) {
    OutcomeSet<4> set;
    return f(set);
  }
  OutcomeSet<std::size_t{1} << kMaxGridAgents> set;
  return f(set);
}

}  // namespace

const char* MoveName(Move move) {
  switch (move) {
    case Move::kLeft: return "Left";
    case Move::kRight: return "Right";
    case Move::kDown: return "Down";
    case Move::kUp: return "Up";
  }
  return "?";
}

struct GridGame::Index {
  // A legal move out of a cell; success < 1 only for a barrier move.
  struct Step {
    std::int32_t target = 0;
    double success = 1.0;
    Move move = Move::kLeft;
  };
  // Each agent's intended cell and its chance of arriving; `random` marks barrier moves.
  struct Intent {
    Cells to{};
    std::array<double, kMaxGridAgents> success{};
    unsigned random = 0;
  };

  explicit Index(const GridSpec& spec);

  const std::uint16_t* at(StateId s) const { return cells.data() + std::size_t(s) * n; }
  template <typename C>
  std::uint64_t code(const C& c) const {
    std::uint64_t key = 0;
    for (int i = 0; i < n; ++i) key = key * num_cells + std::uint64_t(c[i]);
    return key;
  }
  StateId find(std::uint64_t key) const {
    if (!dense.empty()) return dense[key];
    const auto it = sparse.find(key);
    return it == sparse.end() ? kNoState : it->second;
  }
  bool admissible(const Cells& c) const;
  Intent intent(StateId s, std::span<const int> joint) const;
  unsigned resolve(const std::uint16_t* from, Cells& to) const;
  Outcome finish(const std::uint16_t* from, Cells& to, double probability) const;
  template <typename Set>
  void expand(StateId s, const Intent& intent, Set& set) const;

  int n = 0;
  int num_cells = 0;
  Cells goal{};
  double goal_reward = 0, collision_reward = 0, step_reward = 0;
  std::vector<std::array<Step, kNumMoves>> steps;  // per cell: its legal moves first
  std::vector<std::uint8_t> num_steps;              // per cell
  std::vector<std::uint16_t> cells;                 // n per state
  std::vector<std::uint8_t> terminal;               // per state
  std::vector<StateId> dense;                       // joint-position code -> state
  std::unordered_map<std::uint64_t, StateId> sparse;
  StateId start = kNoState;
};

GridGame::Index::Index(const GridSpec& spec)
    : n(spec.num_agents),
      num_cells(spec.width * spec.height),
      goal_reward(spec.goal_reward),
      collision_reward(spec.collision_reward),
      step_reward(spec.step_reward),
      steps(num_cells),
      num_steps(num_cells, 0) {
  std::vector<int> open;
  for (int c = 0; c < num_cells; ++c) {
    if (spec.walls[c]) continue;
    open.push_back(c);
    for (Move m : kMoves) {
      const int t = GridNeighbour(spec, c, m);
      if (t >= 0) steps[c][num_steps[c]++] = {t, GridMoveSuccess(spec, c, t, m), m};
    }
  }
  for (int i = 0; i < n; ++i) goal[i] = spec.goals[i];
  std::int64_t codes = 1;
  for (int i = 0; i < n && codes <= kMaxDenseCodes; ++i) codes *= num_cells;
  if (codes <= kMaxDenseCodes) dense.assign(std::size_t(codes), kNoState);

  // Agent 0 varies slowest, so ids follow the lexicographic order of positions.
  const int m = static_cast<int>(open.size());
  Cells digit{}, c{};
  while (true) {
    for (int i = 0; i < n; ++i) c[i] = open[digit[i]];
    if (admissible(c)) {
      const auto id = static_cast<StateId>(terminal.size());
      bool done = false;
      for (int i = 0; i < n; ++i) {
        cells.push_back(static_cast<std::uint16_t>(c[i]));
        done = done || c[i] == goal[i];
      }
      terminal.push_back(done);
      if (dense.empty()) sparse.emplace(code(c), id);
      else dense[code(c)] = id;
    }
    int i = n - 1;
    while (i >= 0 && ++digit[i] == m) digit[i--] = 0;
    if (i < 0) break;
  }
  start = find(code(spec.starts));
  LAMAS_CHECK(start != kNoState && !terminal[start], "the start position is a state");
}

// A shared cell must be the goal of one of the agents on it.
bool GridGame::Index::admissible(const Cells& c) const {
  for (int i = 0; i < n; ++i) {
    bool shared = false, goal_here = false;
    for (int j = 0; j < n; ++j) {
      if (c[j] != c[i]) continue;
      shared = shared || j != i;
      goal_here = goal_here || goal[j] == c[i];
    }
    if (shared && !goal_here) return false;
  }
  return true;
}

GridGame::Index::Intent GridGame::Index::intent(StateId s, std::span<const int> joint) const {
  LAMAS_CHECK(s >= 0 && std::size_t(s) < terminal.size() && !terminal[s],
              "outcomes need a non-terminal state");
  LAMAS_CHECK(int(joint.size()) == n, "one action per agent");
  const std::uint16_t* from = at(s);
  Intent intent;
  for (int i = 0; i < n; ++i) {
    LAMAS_CHECK(joint[i] >= 0 && joint[i] < num_steps[from[i]], "action out of range");
    const Step& step = steps[from[i]][joint[i]];
    intent.to[i] = step.target;
    intent.success[i] = step.success;
    if (step.success < 1.0) intent.random |= 1u << i;
  }
  return intent;
}

// Applies the collision rule to `to` in place; returns the agents that collided.
unsigned GridGame::Index::resolve(const std::uint16_t* from, Cells& to) const {
  unsigned involved = 0;
  while (true) {
    unsigned clash = 0;
    for (int i = 0; i < n; ++i) {
      bool shared = false, goal_here = to[i] == goal[i];
      for (int j = 0; j < n; ++j) {
        if (j == i || to[j] != to[i]) continue;
        shared = true;
        goal_here = goal_here || to[i] == goal[j];
      }
      if (shared && !goal_here) clash |= 1u << i;
    }
    involved |= clash;
    bool bounced = false;  // each round bounces a mover, so this ends within n rounds
    for (int i = 0; i < n; ++i) {
      if ((clash >> i & 1u) && to[i] != from[i]) {
        to[i] = from[i];
        bounced = true;
      }
    }
    if (!bounced) return involved;
  }
}

Outcome GridGame::Index::finish(const std::uint16_t* from, Cells& to, double probability) const {
  Outcome o;
  o.probability = probability;
  const unsigned involved = resolve(from, to);
  o.collision = involved != 0;
  for (int i = 0; i < n; ++i) {
    const bool arrived = to[i] == goal[i];
    o.goal_mask |= unsigned(arrived) << i;
    o.reward[i] = (involved >> i & 1u) ? collision_reward : arrived ? goal_reward : step_reward;
  }
  o.next = find(code(to));
  LAMAS_CHECK(o.next != kNoState, "the collision rule produced a joint position that is not a state");
  return o;
}

// Every combination of barrier successes (bit set) and failures (the agent stays).
template <typename Set>
void GridGame::Index::expand(StateId s, const Intent& intent, Set& set) const {
  const std::uint16_t* from = at(s);
  for (unsigned success = intent.random;; success = (success - 1) & intent.random) {
    Cells to = intent.to;
    double p = 1.0;
    for (int i = 0; i < n; ++i) {
      if (!(intent.random >> i & 1u)) continue;
      if (success >> i & 1u) {
        p *= intent.success[i];
      } else {
        p *= 1.0 - intent.success[i];
        to[i] = from[i];
      }
    }
    set.add(finish(from, to, p));
    if (success == 0) return;
  }
}

GridGame::GridGame(GridSpec spec) : spec_(std::move(spec)) {
  if (const auto problem = FindGridSpecProblem(spec_)) {
    throw UsageError("grid " + spec_.name + ": " + problem->text);
  }
  index_ = std::make_shared<const Index>(spec_);
}

std::vector<int> GridGame::positions(StateId s) const {
  LAMAS_CHECK(s >= 0 && s < num_states(), "state out of range");
  const std::uint16_t* c = index_->at(s);
  return std::vector<int>(c, c + index_->n);
}

StateId GridGame::state_of(std::span<const int> cells) const {
  LAMAS_CHECK(int(cells.size()) == index_->n, "one cell per agent");
  for (int c : cells) {
    if (c < 0 || c >= index_->num_cells) return kNoState;
  }
  return index_->find(index_->code(cells));
}

std::vector<Move> GridGame::legal_moves(StateId s, int agent) const {
  std::vector<Move> moves;
  const int count = num_actions(s, agent);
  for (int a = 0; a < count; ++a) moves.push_back(index_->steps[index_->at(s)[agent]][a].move);
  return moves;
}

std::string GridGame::name() const { return spec_.name; }
int GridGame::num_agents() const { return index_->n; }
int GridGame::num_states() const { return static_cast<int>(index_->terminal.size()); }
StateId GridGame::start_state() const { return index_->start; }

bool GridGame::is_terminal(StateId s) const {
  LAMAS_CHECK(s >= 0 && s < num_states(), "state out of range");
  return index_->terminal[s];
}

int GridGame::num_actions(StateId s, int agent) const {
  LAMAS_CHECK(agent >= 0 && agent < index_->n, "agent out of range");
  return is_terminal(s) ? 0 : index_->num_steps[index_->at(s)[agent]];
}

std::string GridGame::action_name(StateId s, int agent, int action) const {
  LAMAS_CHECK(action >= 0 && action < num_actions(s, agent), "action out of range");
  return MoveName(index_->steps[index_->at(s)[agent]][action].move);
}

std::string GridGame::state_name(StateId s) const {
  std::string name = "(";
  for (int c : positions(s)) {
    if (name.size() > 1) name += ' ';
    name += std::to_string(c);
  }
  name += ')';
  return name;
}

// One character per cell: agent `1`-`4` (`*` for several), else wall `#`, goal
// `a`-`d` (`+` for a goal of several agents), barrier `^`, empty `.`.
std::string GridGame::render(StateId s) const {
  const std::vector<int> at = positions(s);
  std::string board;
  for (int y = spec_.height - 1; y >= 0; --y) {
    for (int x = 0; x < spec_.width; ++x) {
      const int c = spec_.cell(x, y);
      const auto agents = std::count(at.begin(), at.end(), c);
      const auto goals = std::count(spec_.goals.begin(), spec_.goals.end(), c);
      char mark = '.';
      if (agents > 0) {
        mark = agents > 1 ? '*' : char('1' + (std::find(at.begin(), at.end(), c) - at.begin()));
      } else if (spec_.walls[c]) {
        mark = '#';
      } else if (goals > 0) {
        const auto first = std::find(spec_.goals.begin(), spec_.goals.end(), c);
        mark = goals > 1 ? '+' : char('a' + (first - spec_.goals.begin()));
      } else if (spec_.barriers[c]) {
        mark = '^';
      }
      board += mark;
      board += x + 1 < spec_.width ? ' ' : '\n';
    }
  }
  return board;
}

std::string GridGame::render_legend() const {
  const int n = spec_.num_agents;
  const auto range = [n](char first) {
    return n == 1 ? std::string(1, first) : std::string(1, first) + (n == 2 ? ", " : "-") + char(first + n - 1);
  };
  std::string text = "legend: " + range('1') + " agents; " + range('a') + " their goals (a is agent 1's)";
  if (std::set<int>(spec_.goals.begin(), spec_.goals.end()).size() < spec_.goals.size()) text += "; + a shared goal";
  text += "; * agents in one cell";
  if (std::count(spec_.walls.begin(), spec_.walls.end(), true) > 0) text += "; # wall";
  if (std::count(spec_.barriers.begin(), spec_.barriers.end(), true) > 0) {
    text += "; ^ barrier (moving across it may fail)";
  }
  return text + "; . empty\n";
}

RewardBounds GridGame::reward_bounds(int agent) const {
  LAMAS_CHECK(agent >= 0 && agent < index_->n, "agent out of range");
  const auto [lo, hi] = std::minmax({spec_.goal_reward, spec_.collision_reward, spec_.step_reward});
  return {lo, hi};
}

void GridGame::outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const {
  Index::Intent intent = index_->intent(s, joint);
  if (intent.random == 0) {
    out.assign(1, index_->finish(index_->at(s), intent.to, 1.0));
    return;
  }
  WithOutcomeSet(intent.random, [&](auto& set) {
    index_->expand(s, intent, set);
    out.assign(set.item.begin(), set.item.begin() + set.size);
  });
}

// Deterministic joint actions (all of GG1) skip the outcome list entirely.
Outcome GridGame::sample(StateId s, std::span<const int> joint, double u) const {
  Index::Intent intent = index_->intent(s, joint);
  if (intent.random == 0) return index_->finish(index_->at(s), intent.to, 1.0);
  return WithOutcomeSet(intent.random, [&](auto& set) {
    index_->expand(s, intent, set);
    double cumulative = 0.0;
    for (int k = 0; k < set.size; ++k) {
      cumulative += set.item[k].probability;
      if (u < cumulative) return set.item[k];
    }
    return set.item[set.size - 1];
  });
}

}  // namespace lamas
