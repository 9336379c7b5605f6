#include "tests/fuzz/fuzz_entries.hpp"

#include <cmath>
#include <string_view>

#include "common/automata/probability_table.hpp"
#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"
#include "common/games/grid_games.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas::fuzz {
namespace {

// Bounds on how much of an accepted game is exercised, so one input stays fast.
constexpr int kMaxStatesVisited = 256;
constexpr int kMaxJointActionsVisited = 4096;
// GridGame enumerates open^agents joint positions; larger layouts are only parsed.
constexpr long long kMaxGridPositions = 20000;

void Expect(bool condition, const std::string& what) {
  if (!condition) throw FuzzFinding(what);
}

std::string Where(const MarkovGame& game, StateId s) {
  return game.name() + " state " + std::to_string(s);
}

void ExerciseOutcomes(const MarkovGame& game, StateId s, std::span<const int> joint,
                      std::vector<Outcome>& out) {
  game.outcomes(s, joint, out);
  Expect(!out.empty(), Where(game, s) + ": a joint action without outcomes");
  double sum = 0.0;
  for (const Outcome& o : out) {
    Expect(o.probability > 0.0, Where(game, s) + ": outcome probability not positive");
    Expect(o.next >= 0 && o.next < game.num_states(), Where(game, s) + ": next state out of range");
    for (int i = 0; i < game.num_agents(); ++i) {
      const RewardBounds b = game.reward_bounds(i);
      Expect(o.reward[i] >= b.min && o.reward[i] <= b.max, Where(game, s) + ": reward out of bounds");
    }
    sum += o.probability;
  }
  Expect(std::abs(sum - 1.0) <= 1e-9, Where(game, s) + ": outcome probabilities do not sum to 1");
  for (const double u : {0.0, 0.5, std::nextafter(1.0, 0.0)}) {
    const StateId next = game.sample(s, joint, u).next;
    Expect(next >= 0 && next < game.num_states(), Where(game, s) + ": sampled state out of range");
  }
}

// What every accepted game must offer an algorithm (markov_game.hpp).
void ExerciseGame(const MarkovGame& game) {
  const int n = game.num_agents();
  Expect(n >= 1 && n <= kMaxAgents, "agent count out of range");
  Expect(game.start_state() >= 0 && game.start_state() < game.num_states() &&
             !game.is_terminal(game.start_state()),
         "start state out of range or terminal");
  for (int i = 0; i < n; ++i) {
    const RewardBounds b = game.reward_bounds(i);
    Expect(std::isfinite(b.min) && std::isfinite(b.max) && b.min < b.max, "bad reward bounds");
  }
  for (const StateId s : game.random_start_states()) {
    Expect(s >= 0 && s < game.num_states() && !game.is_terminal(s), "bad random start state");
  }
  const ProbabilityTable table(game);
  std::vector<Outcome> out;
  int joints = 0;
  for (StateId s = 0; s < std::min(game.num_states(), kMaxStatesVisited); ++s) {
    (void)game.state_name(s);
    (void)game.render(s);
    for (int i = 0; i < n; ++i) {
      const int r = game.num_actions(s, i);
      Expect(game.is_terminal(s) ? r == 0 : r >= 1, Where(game, s) + ": wrong action count");
      for (int a = 0; a < r; ++a) (void)game.action_name(s, i, a);
    }
    if (game.is_terminal(s) || joints > kMaxJointActionsVisited) continue;
    ForEachJointAction(game, s, [&](std::span<const int> joint) {
      if (++joints <= kMaxJointActionsVisited) ExerciseOutcomes(game, s, joint, out);
    });
  }
}

// "Every game can be exported ... and loading the export gives identical runs."
void ExpectExportRoundTrip(const MarkovGame& game) {
  if (CountStateActionTuples(game) > kMaxJointActionsVisited) return;
  try {
    const GamePtr again = GameFromText(ToText(game), "export");
    Expect(GameHash(*again) == GameHash(game), game.name() + ": export changes the game hash");
  } catch (const UsageError& e) {
    throw FuzzFinding(game.name() + ": its own export is refused: " + e.what());
  }
}

bool RunGameText(std::span<const std::uint8_t> bytes) {
  GamePtr game;
  try {
    game = GameFromText(std::string(bytes.begin(), bytes.end()), "fuzz.textproto");
  } catch (const UsageError&) {
    return false;
  }
  ExerciseGame(*game);
  ExpectExportRoundTrip(*game);
  return true;
}

bool RunGameDefinition(std::span<const std::uint8_t> bytes) {
  proto::MarkovGameDef def;
  if (!def.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) return false;
  GamePtr game;
  try {
    game = GameFromDefinition(def, "wire");
  } catch (const UsageError&) {
    return false;
  }
  ExerciseGame(*game);
  ExpectExportRoundTrip(*game);
  return true;
}

long long JointPositions(const GridSpec& spec) {
  long long open = 0;
  for (const bool wall : spec.walls) open += wall ? 0 : 1;
  long long joint = 1;
  for (int i = 0; i < spec.num_agents && joint <= kMaxGridPositions; ++i) joint *= open;
  return joint;
}

bool RunGridLayout(std::span<const std::uint8_t> bytes) {
  GridSpec spec;
  try {
    spec = ParseGridLayout(std::string(bytes.begin(), bytes.end()));
  } catch (const UsageError&) {
    return false;
  }
  const std::string text = FormatGridLayout(spec);
  try {
    Expect(FormatGridLayout(ParseGridLayout(text)) == text, "layout round trip changes the layout");
  } catch (const UsageError& e) {
    throw FuzzFinding(std::string("its own formatted layout is refused: ") + e.what());
  }
  if (JointPositions(spec) > kMaxGridPositions) return true;
  try {
    const GridGame game(spec);
    ExerciseGame(game);
  } catch (const UsageError& e) {
    throw FuzzFinding(std::string("a parsed layout is refused by GridGame: ") + e.what());
  }
  return true;
}

// The loader's edge: bytes -> frame check -> parse -> validation -> restore.
// The first byte picks the layer: even, the rest is a whole file; odd, it is a
// payload, so the fuzzer can reach the validation past the checksum.
bool RunCheckpoint(std::span<const std::uint8_t> bytes) {
  static const GamePtr game = MakeGG1();
  static const std::string hash = GameHash(*game);
  if (bytes.empty()) return false;
  const std::string_view rest(reinterpret_cast<const char*>(bytes.data()) + 1, bytes.size() - 1);
  proto::StoreCheckpoint checkpoint;
  if (bytes[0] % 2 == 0) {
    try {
      checkpoint = DecodeCheckpoint(rest);
    } catch (const UsageError&) {
      return false;
    }
  } else if (!checkpoint.ParseFromArray(rest.data(), static_cast<int>(rest.size()))) {
    return false;
  }
  ProbabilityTable table(*game);
  if (!ValidateAgainst(checkpoint, table, hash).empty()) return false;
  (void)ValidatePositions(checkpoint, *game);
  RestoreTable(checkpoint, table);
  Expect(table.sha256() == checkpoint.table_sha256(), "a validated checkpoint restores differently");
  Expect(DecodeCheckpoint(EncodeCheckpoint(checkpoint)).SerializeAsString() ==
             checkpoint.SerializeAsString(),
         "a validated checkpoint does not survive its own encoding");
  return true;
}

}  // namespace

const std::vector<FuzzEntry>& FuzzEntries() {
  static const std::vector<FuzzEntry> entries = {
      {"game_text", RunGameText},
      {"game_definition", RunGameDefinition},
      {"grid_layout", RunGridLayout},
      {"checkpoint", RunCheckpoint},
  };
  return entries;
}

const FuzzEntry* FindFuzzEntry(const std::string& name) {
  for (const FuzzEntry& entry : FuzzEntries()) {
    if (name == entry.name) return &entry;
  }
  return nullptr;
}

}  // namespace lamas::fuzz
