#include "common/games/scaling_games.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "common/core/counter_rng.hpp"
#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {
namespace {

// Draw purposes of the random game (the counter's `step` word).
enum RandomDraw : std::uint64_t { kNextState = 1, kProbability = 2, kReward = 3 };

}  // namespace

std::string CornerGridName(int size, int agents) {
  std::string name = "grid" + std::to_string(size);
  return agents == 2 ? name : name + "x" + std::to_string(agents);
}

std::string CornerGridLayout(int size, int agents) {
  if (size < 3 || size > 16) throw UsageError("corner grids need a size in 3..16");
  if (agents < 2 || agents > 3) throw UsageError("corner grids have 2 or 3 agents");
  // Rows top first; cell tokens as in grid_game.hpp.
  std::vector<std::vector<std::string>> rows(size, std::vector<std::string>(size));
  auto at = [&](int x, int y) -> std::string& { return rows[size - 1 - y][x]; };
  at(0, 0) += "A";
  at(size - 1, size - 1) += "a";
  at(size - 1, 0) += "B";
  at(0, size - 1) += "b";
  if (agents == 3) {
    at(1, 0) += "C";
    at(size - 2, size - 1) += "c";
  }
  std::string text = "// " + std::to_string(size) + "x" + std::to_string(size) + ", " +
                     std::to_string(agents) + " agents, goals in the opposite corners (scaling_games.hpp)\n";
  text += "name: " + CornerGridName(size, agents) + "\n";
  for (const auto& row : rows) {
    for (int x = 0; x < size; ++x) {
      const std::string& cell = row[x].empty() ? std::string(".") : row[x];
      text += cell + std::string(x + 1 < size ? 4 - std::min<std::size_t>(cell.size(), 3) : 0, ' ');
    }
    text += "\n";
  }
  return text;
}

GamePtr MakeCornerGrid(int size, int agents) {
  return std::make_shared<const GridGame>(ParseGridLayout(CornerGridLayout(size, agents)));
}

std::string RandomGameName(const RandomGameSpec& spec) { return "random" + std::to_string(spec.states); }

proto::MarkovGameDef RandomGameDefinition(const RandomGameSpec& spec) {
  if (spec.states < 2 || spec.states > 100000) throw UsageError("random games need 2..100000 states");
  if (spec.agents < 1 || spec.agents > kMaxAgents) throw UsageError("random games need 1..8 agents");
  if (spec.actions < 1 || spec.actions > 16) throw UsageError("random games need 1..16 actions");
  if (spec.outcomes < 1 || spec.outcomes > spec.states) {
    throw UsageError("random games need 1..states outcomes per joint action");
  }
  const CounterRng rng(spec.seed, 0);
  proto::MarkovGameDef def;
  def.set_name(RandomGameName(spec));
  def.set_num_agents(spec.agents);
  def.set_start_state(0);
  for (int i = 0; i < spec.agents; ++i) {
    proto::RewardRange* bounds = def.add_reward_bounds();
    bounds->set_min(0.0);
    bounds->set_max(1.0);
  }
  std::vector<int> joint(spec.agents, 0);
  std::vector<int> next;
  for (int s = 0; s < spec.states; ++s) {
    proto::State* state = def.add_states();
    // (names appended, not prefixed: "s" + std::string&& trips GCC 12's -Wrestrict)
    state->set_name(std::string("s").append(std::to_string(s)));
    for (int i = 0; i < spec.agents; ++i) {
      proto::AgentActions* actions = state->add_agent_actions();
      for (int a = 0; a < spec.actions; ++a) actions->add_names(std::string("a").append(std::to_string(a)));
    }
    std::fill(joint.begin(), joint.end(), 0);
    for (int j = 0;; ++j) {  // joint actions, agent n-1 fastest
      proto::JointTransition* transition = state->add_transitions();
      for (int a : joint) transition->add_joint_action(a);
      std::vector<double> reward(spec.agents);
      for (int i = 0; i < spec.agents; ++i) reward[i] = rng.uniform(kReward, Stream::kBaseline, s, j * kMaxAgents + i);
      next.clear();
      for (int k = 0; static_cast<int>(next.size()) < spec.outcomes; ++k) {
        const int candidate = static_cast<int>(rng.below(spec.states, kNextState, Stream::kBaseline, s, j * 64 + k));
        if (std::find(next.begin(), next.end(), candidate) == next.end()) next.push_back(candidate);
      }
      // Weights in [1, 3): no outcome is negligible; normalised, the last takes the rest.
      std::vector<double> weight(spec.outcomes);
      double total = 0.0;
      for (int k = 0; k < spec.outcomes; ++k) {
        weight[k] = 1.0 + 2.0 * rng.uniform(kProbability, Stream::kBaseline, s, j * 64 + k);
        total += weight[k];
      }
      double assigned = 0.0;
      for (int k = 0; k < spec.outcomes; ++k) {
        proto::Outcome* outcome = transition->add_outcomes();
        const double p = k + 1 < spec.outcomes ? weight[k] / total : 1.0 - assigned;
        assigned += p;
        outcome->set_probability(p);
        outcome->set_next_state(next[k]);
        for (double r : reward) outcome->add_reward(r);
      }
      int i = spec.agents - 1;
      while (i >= 0 && ++joint[i] == spec.actions) joint[i--] = 0;
      if (i < 0) break;
    }
  }
  return def;
}

GamePtr MakeRandomGame(const RandomGameSpec& spec) {
  return GameFromDefinition(RandomGameDefinition(spec), RandomGameName(spec));
}

}  // namespace lamas
