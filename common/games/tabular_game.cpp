#include "common/games/tabular_game.hpp"

#include <filesystem>

#include "common/core/error.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {

JointLayout::JointLayout(std::span<const int> sizes) : num_agents(static_cast<int>(sizes.size())) {
  LAMAS_CHECK(num_agents <= kMaxAgents, "too many agents for a joint action");
  for (int i = num_agents - 1; i >= 0; --i) {
    size[i] = sizes[i];
    stride[i] = count;
    if (sizes[i] > 0 && count <= kMaxJointActions / sizes[i]) {
      count *= sizes[i];
    } else {
      count = sizes[i] > 0 ? kMaxJointActions + 1 : 0;
    }
  }
}

std::int64_t JointLayout::index(std::span<const int> joint) const {
  if (static_cast<int>(joint.size()) != num_agents) return -1;
  std::int64_t slot = 0;
  for (int i = 0; i < num_agents; ++i) {
    if (joint[i] < 0 || joint[i] >= size[i]) return -1;
    slot += joint[i] * stride[i];
  }
  return slot;
}

namespace {

std::string NameFromSource(const std::string& source) {
  const std::string stem = std::filesystem::path(source).stem().string();
  return stem.empty() ? "game" : stem;
}

Outcome ToOutcome(const proto::Outcome& o, int num_agents) {
  Outcome out;
  out.probability = o.probability();
  out.next = o.next_state();
  for (int i = 0; i < num_agents; ++i) out.reward[i] = o.reward(i);
  for (int agent : o.goal_agents()) out.goal_mask |= 1u << agent;
  out.collision = o.collision();
  return out;
}

}  // namespace

TabularGame::TabularGame(const proto::MarkovGameDef& def, const std::string& source)
    : name_(def.name().empty() ? NameFromSource(source) : def.name()),
      num_agents_(def.num_agents()),
      start_state_(def.start_state()) {
  for (const proto::RewardRange& r : def.reward_bounds()) bounds_.push_back({r.min(), r.max()});
  states_.reserve(def.states_size());
  for (const proto::State& s : def.states()) {
    StateEntry& entry = states_.emplace_back();
    entry.name = s.name();
    entry.picture = s.picture();
    entry.terminal = s.terminal();
    entry.first_joint = static_cast<std::int64_t>(joints_.size());
    if (entry.terminal) continue;
    std::array<int, kMaxAgents> sizes{};
    for (int i = 0; i < num_agents_; ++i) {
      const proto::AgentActions& actions = s.agent_actions(i);
      sizes[i] = actions.names_size();
      entry.first_name[i] = static_cast<int>(action_names_.size());
      action_names_.insert(action_names_.end(), actions.names().begin(), actions.names().end());
    }
    entry.layout = JointLayout(std::span<const int>(sizes.data(), num_agents_));
    joints_.resize(joints_.size() + entry.layout.count);
    // Transitions may come in any order; place each at its mixed-radix slot.
    for (const proto::JointTransition& t : s.transitions()) {
      const std::int64_t slot = entry.layout.index(std::span<const int>(t.joint_action().data(), t.joint_action_size()));
      LAMAS_CHECK(slot >= 0, "game definition was not validated");
      JointEntry& joint = joints_[entry.first_joint + slot];
      joint.first_outcome = static_cast<std::int64_t>(outcomes_.size());
      joint.num_outcomes = t.outcomes_size();
      double cumulative = 0.0;
      for (const proto::Outcome& o : t.outcomes()) {
        outcomes_.push_back(ToOutcome(o, num_agents_));
        cumulative += o.probability();
        cumulative_.push_back(cumulative);
      }
    }
  }
  if (def.random_start_states_size() > 0) {
    random_starts_.assign(def.random_start_states().begin(), def.random_start_states().end());
  } else {
    random_starts_ = NonTerminalStates(*this);
  }
}

const TabularGame::StateEntry& TabularGame::state(StateId s) const {
  LAMAS_CHECK(s >= 0 && s < num_states(), "state id out of range");
  return states_[s];
}

const TabularGame::JointEntry& TabularGame::joint_entry(StateId s,
                                                        std::span<const int> joint) const {
  const StateEntry& entry = state(s);
  LAMAS_CHECK(!entry.terminal, "a terminal state has no joint actions");
  const std::int64_t slot = entry.layout.index(joint);
  LAMAS_CHECK(slot >= 0, "joint action has the wrong length or an action out of range");
  return joints_[entry.first_joint + slot];
}

int TabularGame::num_actions(StateId s, int agent) const {
  LAMAS_CHECK(agent >= 0 && agent < num_agents_, "agent out of range");
  const StateEntry& entry = state(s);
  return entry.terminal ? 0 : entry.layout.size[agent];
}

std::string TabularGame::action_name(StateId s, int agent, int action) const {
  LAMAS_CHECK(action >= 0 && action < num_actions(s, agent), "action out of range");
  return action_names_[state(s).first_name[agent] + action];
}

std::string TabularGame::render(StateId s) const {
  const StateEntry& entry = state(s);
  return entry.picture.empty() ? entry.name : entry.picture;
}

RewardBounds TabularGame::reward_bounds(int agent) const {
  LAMAS_CHECK(agent >= 0 && agent < num_agents_, "agent out of range");
  return bounds_[agent];
}

void TabularGame::outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const {
  const JointEntry& entry = joint_entry(s, joint);
  const auto first = outcomes_.begin() + entry.first_outcome;
  out.assign(first, first + entry.num_outcomes);
}

Outcome TabularGame::sample(StateId s, std::span<const int> joint, double u) const {
  const JointEntry& entry = joint_entry(s, joint);
  const std::int64_t last = entry.first_outcome + entry.num_outcomes - 1;
  for (std::int64_t k = entry.first_outcome; k < last; ++k) {
    if (u < cumulative_[k]) return outcomes_[k];
  }
  return outcomes_[last];  // also when u is within rounding of 1, as the default does
}

}  // namespace lamas
