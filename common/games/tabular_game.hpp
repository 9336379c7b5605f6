// File: tabular_game.hpp
// A MarkovGame stored as flat tables, built from a validated MarkovGameDef
// (common/proto/markov_game.proto). This is what game files and matrix games become;
// GameFromDefinition (game_file.hpp) is the public entry point.
//
// Lookups are O(n): each state keeps the mixed-radix strides of its joint actions
// (agent n-1 fastest, the ForEachJointAction order), so a joint action maps to one
// slot of a flat transition array whose outcomes are contiguous.
//
// Example:
//   ValidateGameDefinition(def, "chain.textproto");  // throws UsageError
//   auto game = std::make_shared<TabularGame>(def, "chain.textproto");
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas {
namespace proto {
class MarkovGameDef;
}

// The mixed-radix layout of one state's joint actions (agent n-1 fastest, the
// ForEachJointAction order); shared by validation and the tables.
struct JointLayout {
  int num_agents = 0;
  std::array<int, kMaxAgents> size{};
  std::array<std::int64_t, kMaxAgents> stride{};
  std::int64_t count = 1;  // product of the sizes (saturates past kMaxJointActions)

  static constexpr std::int64_t kMaxJointActions = std::int64_t{1} << 40;

  JointLayout() = default;
  explicit JointLayout(std::span<const int> sizes);
  // -1 when `joint` has the wrong length or an action out of range.
  std::int64_t index(std::span<const int> joint) const;
};

// Throws UsageError with one line naming `source`, the field, the state (index and
// name) and the joint action when one is involved.
void ValidateGameDefinition(const proto::MarkovGameDef& def, const std::string& source);

class TabularGame : public MarkovGame {
 public:
  // `def` must have passed ValidateGameDefinition. An empty def.name() takes the
  // stem of `source` (e.g. "chain" for "examples/chain.textproto").
  TabularGame(const proto::MarkovGameDef& def, const std::string& source);

  std::string name() const override { return name_; }
  int num_agents() const override { return num_agents_; }
  int num_states() const override { return static_cast<int>(states_.size()); }
  StateId start_state() const override { return start_state_; }
  bool is_terminal(StateId s) const override { return state(s).terminal; }
  int num_actions(StateId s, int agent) const override;
  std::string action_name(StateId s, int agent, int action) const override;
  std::string state_name(StateId s) const override { return state(s).name; }
  std::string render(StateId s) const override;
  RewardBounds reward_bounds(int agent) const override;
  void outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const override;
  Outcome sample(StateId s, std::span<const int> joint, double u) const override;
  std::vector<StateId> random_start_states() const override { return random_starts_; }

 private:
  struct StateEntry {
    std::string name;
    std::string picture;
    bool terminal = false;
    std::int64_t first_joint = 0;  // slot of joint action (0, ..., 0) in joints_
    JointLayout layout;
    std::array<int, kMaxAgents> first_name{};  // agent's first entry in action_names_
  };
  struct JointEntry {
    std::int64_t first_outcome = 0;
    int num_outcomes = 0;
  };

  const StateEntry& state(StateId s) const;
  const JointEntry& joint_entry(StateId s, std::span<const int> joint) const;

  std::string name_;
  int num_agents_ = 0;
  StateId start_state_ = kNoState;
  std::vector<RewardBounds> bounds_;
  std::vector<StateEntry> states_;
  std::vector<std::string> action_names_;
  std::vector<JointEntry> joints_;
  std::vector<Outcome> outcomes_;
  // cumulative_[k]: sum of the probabilities of the joint's outcomes up to k, summed
  // in order from 0 exactly as MarkovGame::sample does, so sample() matches it.
  std::vector<double> cumulative_;
  std::vector<StateId> random_starts_;
};

}  // namespace lamas
