#include "common/games/game_file.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>

#include "common/core/error.hpp"
#include "common/core/sha256.hpp"
#include "common/games/tabular_game.hpp"
#include "common/games/text_file.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {
namespace {

// The first parse error as "source:line:column: message" (1-based), instead of
// protobuf's default of logging every error to stderr.
class FirstErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!first_.empty()) return;
    first_ = std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

void AddState(const MarkovGame& game, StateId s, proto::State& state) {
  state.set_name(game.state_name(s));
  state.set_terminal(game.is_terminal(s));
  if (const std::string picture = game.render(s); picture != state.name()) {
    state.set_picture(picture);
  }
  if (state.terminal()) return;
  const int n = game.num_agents();
  for (int i = 0; i < n; ++i) {
    proto::AgentActions& actions = *state.add_agent_actions();
    for (int a = 0; a < game.num_actions(s, i); ++a) actions.add_names(game.action_name(s, i, a));
  }
  std::vector<Outcome> outcomes;
  ForEachJointAction(game, s, [&](std::span<const int> joint) {
    proto::JointTransition& transition = *state.add_transitions();
    transition.mutable_joint_action()->Add(joint.begin(), joint.end());
    game.outcomes(s, joint, outcomes);
    for (const Outcome& o : outcomes) {
      proto::Outcome& out = *transition.add_outcomes();
      out.set_probability(o.probability);
      out.set_next_state(o.next);
      out.mutable_reward()->Add(o.reward.begin(), o.reward.begin() + n);
      for (int i = 0; i < n; ++i) {
        if (o.reached_goal(i)) out.add_goal_agents(i);
      }
      out.set_collision(o.collision);
    }
  });
}

}  // namespace

GamePtr GameFromDefinition(const proto::MarkovGameDef& def, const std::string& source_name) {
  ValidateGameDefinition(def, source_name);
  return std::make_shared<TabularGame>(def, source_name);
}

GamePtr GameFromText(const std::string& textproto, const std::string& source_name) {
  proto::MarkovGameDef def;
  FirstErrorCollector errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(textproto, &def)) {
    throw UsageError(source_name + ":" +
                     (errors.first().empty() ? " not a valid MarkovGameDef" : errors.first()));
  }
  return GameFromDefinition(def, source_name);
}

GamePtr LoadGameFile(const std::string& path) { return GameFromText(ReadTextFile(path), path); }

namespace {

// The definition's fields before its states (field numbers 1 to 4).
proto::MarkovGameDef DefinitionHead(const MarkovGame& game) {
  proto::MarkovGameDef def;
  def.set_name(game.name());
  def.set_num_agents(game.num_agents());
  for (int i = 0; i < game.num_agents(); ++i) {
    const RewardBounds bounds = game.reward_bounds(i);
    proto::RewardRange& range = *def.add_reward_bounds();
    range.set_min(bounds.min);
    range.set_max(bounds.max);
  }
  def.set_start_state(game.start_state());
  return def;
}

// The field after the states (6), omitted when it is the default, which keeps
// exported files short.
void AddRandomStartStates(const MarkovGame& game, proto::MarkovGameDef& def) {
  if (const std::vector<StateId> starts = game.random_start_states(); starts != NonTerminalStates(game)) {
    def.mutable_random_start_states()->Add(starts.begin(), starts.end());
  }
}

}  // namespace

std::string DeterministicBytes(const proto::MarkovGameDef& def) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    LAMAS_CHECK(def.SerializeToCodedStream(&coded), "game definition serialisation failed");
  }
  return bytes;
}

proto::MarkovGameDef ToDefinition(const MarkovGame& game) {
  proto::MarkovGameDef def = DefinitionHead(game);
  for (StateId s = 0; s < game.num_states(); ++s) AddState(game, s, *def.add_states());
  AddRandomStartStates(game, def);
  return def;
}

std::string ToText(const MarkovGame& game) {
  google::protobuf::TextFormat::Printer printer;
  printer.SetUseShortRepeatedPrimitives(true);
  std::string body;
  LAMAS_CHECK(printer.PrintToString(ToDefinition(game), &body), "text format printing failed");
  return "# proto-file: common/proto/markov_game.proto\n"
         "# proto-message: lamas.proto.MarkovGameDef\n" +
         body;
}

// A message's encoding is its fields' encodings in field-number order, so the
// head (fields 1-4), every state as a one-state definition (field 5) and the
// tail (6) concatenate to ToDefinition(game)'s bytes: hashed a state at a time,
// without holding the whole model (about 470 MB for the 65,536 states of a
// 16x16 grid, which every referee and `lamas train` hashed).
std::string GameHash(const MarkovGame& game) {
  Sha256 sha;
  sha.update(DeterministicBytes(DefinitionHead(game)));
  proto::MarkovGameDef one_state;
  for (StateId s = 0; s < game.num_states(); ++s) {
    one_state.clear_states();
    AddState(game, s, *one_state.add_states());
    sha.update(DeterministicBytes(one_state));
  }
  proto::MarkovGameDef tail;
  AddRandomStartStates(game, tail);
  sha.update(DeterministicBytes(tail));
  return sha.hex_digest();
}

}  // namespace lamas
