// Strict validation of a MarkovGameDef: every rule names the source, the proto
// field, the state (index and name) and the joint action, in one line, so a user
// can fix a hand-written file without reading the loader.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "common/core/error.hpp"
#include "common/games/tabular_game.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {
namespace {

constexpr double kProbabilitySumTolerance = 1e-9;

std::string Num(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

// Quotes a user string so that the message stays on one line.
std::string Quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += '?';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <typename Ints>
std::string FormatJoint(const Ints& joint) {
  std::string out = "[";
  for (int a : joint) {
    if (out.size() > 1) out += ' ';
    out += std::to_string(a);
  }
  return out + "]";
}

std::vector<int> DecodeJoint(const JointLayout& layout, std::int64_t slot) {
  std::vector<int> joint(layout.num_agents);
  for (int i = 0; i < layout.num_agents; ++i) {
    joint[i] = static_cast<int>(slot / layout.stride[i]);
    slot %= layout.stride[i];
  }
  return joint;
}

class Validator {
 public:
  Validator(const proto::MarkovGameDef& def, const std::string& source)
      : def_(def), source_(source), n_(def.num_agents()) {}

  void run() {
    check_header();
    for (int s = 0; s < def_.states_size(); ++s) check_state(s);
    check_start_states();
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw UsageError(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  std::string state_label(int s) const {
    return "state " + std::to_string(s) + " (" + Quote(def_.states(s).name()) + ")";
  }

  bool state_in_range(std::int64_t s) const { return s >= 0 && s < def_.states_size(); }

  void check_header() const {
    if (n_ < 1 || n_ > kMaxAgents) {
      fail("", "num_agents is " + std::to_string(n_) + ", must be in 1.." +
                   std::to_string(kMaxAgents));
    }
    if (def_.reward_bounds_size() != n_) {
      fail("", "reward_bounds has " + std::to_string(def_.reward_bounds_size()) +
                   " entries, expected num_agents = " + std::to_string(n_));
    }
    for (int i = 0; i < n_; ++i) {
      const proto::RewardRange& r = def_.reward_bounds(i);
      if (!std::isfinite(r.min()) || !std::isfinite(r.max()) || r.min() >= r.max()) {
        fail("", "reward_bounds[" + std::to_string(i) + "] is [" + Num(r.min()) + ", " +
                     Num(r.max()) + "], needs finite min < max");
      }
    }
    const int start = def_.start_state();
    if (!state_in_range(start)) {
      fail("", "start_state " + std::to_string(start) + " is out of range (" +
                   std::to_string(def_.states_size()) + " states)");
    }
    if (def_.states(start).terminal()) fail("", "start_state is terminal: " + state_label(start));
  }

  void check_state(int s) const {
    const proto::State& state = def_.states(s);
    const std::string where = state_label(s);
    if (state.terminal()) {
      if (state.agent_actions_size() > 0) fail(where, "a terminal state has agent_actions");
      if (state.transitions_size() > 0) fail(where, "a terminal state has transitions");
      return;
    }
    if (state.agent_actions_size() != n_) {
      fail(where, "agent_actions has " + std::to_string(state.agent_actions_size()) +
                      " entries, expected num_agents = " + std::to_string(n_));
    }
    std::vector<int> sizes(n_);
    for (int i = 0; i < n_; ++i) {
      sizes[i] = state.agent_actions(i).names_size();
      if (sizes[i] == 0) {
        fail(where, "agent_actions[" + std::to_string(i) +
                        "].names is empty; a non-terminal state needs a legal action per agent");
      }
    }
    const JointLayout layout(sizes);
    if (layout.count > JointLayout::kMaxJointActions) {
      fail(where, "agent_actions give more than 2^40 joint actions");
    }
    // (slot, transition index), sorted to find duplicates and gaps in O(t log t).
    std::vector<std::pair<std::int64_t, int>> slots;
    for (int t = 0; t < state.transitions_size(); ++t) {
      const proto::JointTransition& transition = state.transitions(t);
      const std::int64_t slot = layout.index(std::span<const int>(transition.joint_action().data(), transition.joint_action_size()));
      if (slot < 0) {
        fail(where + " transitions[" + std::to_string(t) + "]",
             "joint_action " + FormatJoint(transition.joint_action()) +
                 " has the wrong length or an action out of range (action counts " +
                 FormatJoint(sizes) + ")");
      }
      check_outcomes(where + " joint action " + FormatJoint(transition.joint_action()),
                     transition);
      slots.emplace_back(slot, t);
    }
    std::sort(slots.begin(), slots.end());
    for (std::size_t k = 0; k < slots.size(); ++k) {
      if (k > 0 && slots[k].first == slots[k - 1].first) {
        fail(where, "transitions lists joint_action " +
                        FormatJoint(DecodeJoint(layout, slots[k].first)) + " twice (transitions[" +
                        std::to_string(slots[k - 1].second) + "] and [" +
                        std::to_string(slots[k].second) + "])");
      }
    }
    for (std::int64_t k = 0; k < layout.count; ++k) {
      if (k >= static_cast<std::int64_t>(slots.size()) || slots[k].first != k) {
        fail(where, "transitions misses joint_action " + FormatJoint(DecodeJoint(layout, k)) +
                        " (every joint action must be listed once)");
      }
    }
  }

  void check_outcomes(const std::string& where, const proto::JointTransition& transition) const {
    if (transition.outcomes_size() == 0) fail(where, "outcomes is empty");
    double sum = 0.0;
    for (int k = 0; k < transition.outcomes_size(); ++k) {
      const proto::Outcome& o = transition.outcomes(k);
      const std::string at = where + " outcomes[" + std::to_string(k) + "]";
      if (!std::isfinite(o.probability()) || o.probability() <= 0.0) {
        fail(at, "probability is " + Num(o.probability()) + ", must be finite and > 0");
      }
      sum += o.probability();
      if (!state_in_range(o.next_state())) {
        fail(at, "next_state " + std::to_string(o.next_state()) + " is out of range (" +
                     std::to_string(def_.states_size()) + " states)");
      }
      check_rewards(at, o);
      for (int agent : o.goal_agents()) {
        if (agent < 0 || agent >= n_) {
          fail(at, "goal_agents entry " + std::to_string(agent) + " is out of range (" +
                       std::to_string(n_) + " agents)");
        }
      }
    }
    if (std::abs(sum - 1.0) > kProbabilitySumTolerance) {
      fail(where, "outcome probabilities sum to " + Num(sum) + ", not 1");
    }
  }

  void check_rewards(const std::string& at, const proto::Outcome& o) const {
    if (o.reward_size() != n_) {
      fail(at, "reward has " + std::to_string(o.reward_size()) +
                   " entries, expected num_agents = " + std::to_string(n_));
    }
    for (int i = 0; i < n_; ++i) {
      const double r = o.reward(i);
      const proto::RewardRange& bounds = def_.reward_bounds(i);
      if (!std::isfinite(r)) {
        fail(at, "reward[" + std::to_string(i) + "] is " + Num(r) + ", must be finite");
      }
      if (r < bounds.min() || r > bounds.max()) {
        fail(at, "reward[" + std::to_string(i) + "] is " + Num(r) + ", outside reward_bounds[" +
                     std::to_string(i) + "] [" + Num(bounds.min()) + ", " + Num(bounds.max()) +
                     "]");
      }
    }
  }

  void check_start_states() const {
    std::vector<bool> seen(def_.states_size(), false);
    for (int k = 0; k < def_.random_start_states_size(); ++k) {
      const int s = def_.random_start_states(k);
      const std::string at = "random_start_states[" + std::to_string(k) + "]";
      if (!state_in_range(s)) {
        fail(at, "state " + std::to_string(s) + " is out of range (" +
                     std::to_string(def_.states_size()) + " states)");
      }
      if (def_.states(s).terminal()) fail(at, state_label(s) + " is terminal");
      if (seen[s]) fail(at, state_label(s) + " is listed twice");
      seen[s] = true;
    }
  }

  const proto::MarkovGameDef& def_;
  const std::string& source_;
  const int n_;
};

}  // namespace

void ValidateGameDefinition(const proto::MarkovGameDef& def, const std::string& source) {
  Validator(def, source).run();
}

}  // namespace lamas
