// One case per validation rule of GameFromDefinition: each breaks one thing in an
// otherwise valid definition and expects a one-line UsageError that names the
// source, the field and the state.
#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {
namespace {

// State 0 "start": 2 x 3 joint actions; state 1 "mid": one joint action; state 2 "goal".
constexpr char kBase[] = R"pb(
  name: "base"
  num_agents: 2
  reward_bounds { min: -1 max: 1 }
  reward_bounds { min: 0 max: 10 }
  start_state: 0
  random_start_states: [ 0, 1 ]
  states {
    name: "start"
    agent_actions { names: [ "a", "b" ] }
    agent_actions { names: [ "x", "y", "z" ] }
    transitions {
      joint_action: [ 0, 0 ]
      outcomes { probability: 0.5 next_state: 1 reward: [ 0, 5 ] }
      outcomes { probability: 0.5 next_state: 0 reward: [ -1, 0 ] collision: true }
    }
    transitions { joint_action: [ 0, 1 ] outcomes { probability: 1 next_state: 1 reward: [ 0, 0 ] } }
    transitions { joint_action: [ 0, 2 ] outcomes { probability: 1 next_state: 1 reward: [ 0, 0 ] } }
    transitions { joint_action: [ 1, 0 ] outcomes { probability: 1 next_state: 1 reward: [ 0, 0 ] } }
    transitions { joint_action: [ 1, 1 ] outcomes { probability: 1 next_state: 1 reward: [ 0, 0 ] } }
    transitions { joint_action: [ 1, 2 ] outcomes { probability: 1 next_state: 1 reward: [ 0, 0 ] } }
  }
  states {
    name: "mid"
    agent_actions { names: "stay" }
    agent_actions { names: "stay" }
    transitions {
      joint_action: [ 0, 0 ]
      outcomes { probability: 1 next_state: 2 reward: [ 1, 10 ] goal_agents: 1 }
    }
  }
  states { name: "goal" terminal: true }
)pb";

proto::MarkovGameDef Base() {
  proto::MarkovGameDef def;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(kBase, &def));
  return def;
}

proto::Outcome& FirstOutcome(proto::MarkovGameDef& def) {
  return *def.mutable_states(0)->mutable_transitions(0)->mutable_outcomes(0);
}

struct Rule {
  const char* what;
  std::function<void(proto::MarkovGameDef&)> breaks;
  std::vector<std::string> message_contains;
};

const double kNan = std::numeric_limits<double>::quiet_NaN();

const std::vector<Rule>& Rules() {
  static const std::vector<Rule> rules = {
      {"no agents", [](auto& d) { d.set_num_agents(0); }, {"num_agents is 0"}},
      {"too many agents", [](auto& d) { d.set_num_agents(9); }, {"num_agents is 9"}},
      {"bounds count", [](auto& d) { d.mutable_reward_bounds()->RemoveLast(); },
       {"reward_bounds has 1 entries"}},
      {"empty bound range", [](auto& d) { d.mutable_reward_bounds(1)->set_max(0); },
       {"reward_bounds[1]", "min < max"}},
      {"start out of range", [](auto& d) { d.set_start_state(3); }, {"start_state 3"}},
      {"start terminal", [](auto& d) { d.set_start_state(2); },
       {"start_state", "state 2 (\"goal\")"}},
      {"agent_actions count", [](auto& d) { d.mutable_states(1)->mutable_agent_actions()->RemoveLast(); },
       {"state 1 (\"mid\")", "agent_actions has 1 entries"}},
      {"agent without a legal action",
       [](auto& d) { d.mutable_states(1)->mutable_agent_actions(1)->clear_names(); },
       {"state 1 (\"mid\")", "agent_actions[1].names is empty"}},
      {"terminal with actions", [](auto& d) { d.mutable_states(2)->add_agent_actions(); },
       {"state 2 (\"goal\")", "agent_actions"}},
      {"terminal with transitions", [](auto& d) { d.mutable_states(2)->add_transitions(); },
       {"state 2 (\"goal\")", "transitions"}},
      {"missing joint action",
       [](auto& d) { d.mutable_states(0)->mutable_transitions()->RemoveLast(); },
       {"state 0 (\"start\")", "misses joint_action [1 2]"}},
      {"duplicated joint action",
       [](auto& d) {
         d.mutable_states(0)->mutable_transitions(5)->set_joint_action(1, 1);
       },
       {"state 0 (\"start\")", "joint_action [1 1] twice"}},
      {"joint action of wrong length",
       [](auto& d) { d.mutable_states(0)->mutable_transitions(2)->add_joint_action(0); },
       {"state 0 (\"start\") transitions[2]", "joint_action [0 2 0]"}},
      {"joint action out of range",
       [](auto& d) { d.mutable_states(0)->mutable_transitions(2)->set_joint_action(1, 3); },
       {"state 0 (\"start\") transitions[2]", "joint_action [0 3]"}},
      {"zero probability", [](auto& d) { FirstOutcome(d).set_probability(0); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "probability is 0"}},
      {"negative probability", [](auto& d) { FirstOutcome(d).set_probability(-0.5); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "probability is -0.5"}},
      {"non-finite probability", [](auto& d) { FirstOutcome(d).set_probability(kNan); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "probability is nan"}},
      {"probabilities do not sum to 1", [](auto& d) { FirstOutcome(d).set_probability(0.4); },
       {"state 0 (\"start\") joint action [0 0]", "probabilities sum to 0.9, not 1"}},
      {"probabilities off by more than 1e-9",
       [](auto& d) { FirstOutcome(d).set_probability(0.5 + 2e-9); },
       {"state 0 (\"start\") joint action [0 0]", "sum to 1.000000002"}},
      {"next_state out of range", [](auto& d) { FirstOutcome(d).set_next_state(3); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "next_state 3 is out of range"}},
      {"negative next_state", [](auto& d) { FirstOutcome(d).set_next_state(-1); },
       {"state 0 (\"start\")", "next_state -1"}},
      {"reward count", [](auto& d) { FirstOutcome(d).add_reward(0); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "reward has 3 entries"}},
      {"non-finite reward", [](auto& d) { FirstOutcome(d).set_reward(0, kNan); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "reward[0] is nan"}},
      {"reward above its bound", [](auto& d) { FirstOutcome(d).set_reward(1, 10.5); },
       {"state 0 (\"start\")", "reward[1] is 10.5, outside reward_bounds[1] [0, 10]"}},
      {"reward below its bound", [](auto& d) { FirstOutcome(d).set_reward(0, -2); },
       {"state 0 (\"start\")", "reward[0] is -2"}},
      {"goal_agents out of range", [](auto& d) { FirstOutcome(d).add_goal_agents(2); },
       {"state 0 (\"start\") joint action [0 0] outcomes[0]", "goal_agents entry 2"}},
      {"random start out of range", [](auto& d) { d.add_random_start_states(7); },
       {"random_start_states[2]", "state 7 is out of range"}},
      {"random start terminal", [](auto& d) { d.add_random_start_states(2); },
       {"random_start_states[2]", "state 2 (\"goal\") is terminal"}},
      {"random start twice", [](auto& d) { d.add_random_start_states(1); },
       {"random_start_states[2]", "state 1 (\"mid\") is listed twice"}},
  };
  return rules;
}

TEST(GameValidation, TheBaseDefinitionIsValid) {
  const GamePtr game = GameFromDefinition(Base(), "base.textproto");
  EXPECT_EQ(game->num_states(), 3);
  EXPECT_EQ(game->random_start_states(), (std::vector<StateId>{0, 1}));
}

TEST(GameValidation, EachBrokenRuleGivesOneLineNamingSourceFieldAndState) {
  for (const Rule& rule : Rules()) {
    SCOPED_TRACE(rule.what);
    proto::MarkovGameDef def = Base();
    rule.breaks(def);
    std::string message;
    try {
      GameFromDefinition(def, "base.textproto");
      ADD_FAILURE() << "accepted";
      continue;
    } catch (const UsageError& e) {
      message = e.what();
    }
    EXPECT_EQ(message.rfind("base.textproto: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const std::string& part : rule.message_contains) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

TEST(GameValidation, ProbabilitiesWithinTheToleranceAreAccepted) {
  proto::MarkovGameDef def = Base();
  FirstOutcome(def).set_probability(0.5 + 5e-10);
  EXPECT_NO_THROW(GameFromDefinition(def, "base.textproto"));
}

TEST(GameValidation, StateNamesWithNewlinesStayOnOneLine) {
  proto::MarkovGameDef def = Base();
  def.mutable_states(1)->set_name("two\nlines");
  def.mutable_states(1)->mutable_agent_actions()->RemoveLast();
  try {
    GameFromDefinition(def, "base.textproto");
    FAIL() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("state 1 (\"two\\nlines\")"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lamas
