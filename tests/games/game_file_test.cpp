#include "common/games/game_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "common/core/error.hpp"
#include "common/core/sha256.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/scaling_games.hpp"
#include "common/games/matrix_games.hpp"
#include "common/proto/markov_game.pb.h"
#include "tests/games/conformance.hpp"

namespace lamas {
namespace {

const std::string kExamples = std::string(LAMAS_SOURCE_DIR) + "/common/games/examples/";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string UsageMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a UsageError";
  return "";
}

// Every u that could tell two samplers apart: each cumulative boundary, one ulp on
// either side of it, and a regular grid.
std::vector<double> ProbeUniforms(const std::vector<Outcome>& outcomes) {
  std::vector<double> us = {0.0, std::nextafter(1.0, 0.0)};
  for (int k = 1; k < 64; ++k) us.push_back(k / 64.0);
  double cumulative = 0.0;
  for (const Outcome& o : outcomes) {
    cumulative += o.probability;
    for (double u : {std::nextafter(cumulative, 0.0), cumulative, std::nextafter(cumulative, 2.0)}) {
      if (u >= 0.0 && u < 1.0) us.push_back(u);
    }
  }
  return us;
}

void ExpectSameOutcome(const Outcome& a, const Outcome& b, int n) {
  EXPECT_EQ(a.probability, b.probability);
  EXPECT_EQ(a.next, b.next);
  for (int i = 0; i < n; ++i) EXPECT_EQ(a.reward[i], b.reward[i]) << "agent " << i;
  EXPECT_EQ(a.goal_mask, b.goal_mask);
  EXPECT_EQ(a.collision, b.collision);
}

// Exhaustive behavioural equality: every state, joint action, outcome and probe u.
void ExpectSameGame(const MarkovGame& a, const MarkovGame& b) {
  ASSERT_EQ(a.num_agents(), b.num_agents());
  ASSERT_EQ(a.num_states(), b.num_states());
  const int n = a.num_agents();
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.start_state(), b.start_state());
  EXPECT_EQ(a.random_start_states(), b.random_start_states());
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(a.reward_bounds(i).min, b.reward_bounds(i).min);
    EXPECT_EQ(a.reward_bounds(i).max, b.reward_bounds(i).max);
  }
  std::vector<Outcome> out_a, out_b;
  for (StateId s = 0; s < a.num_states(); ++s) {
    SCOPED_TRACE("state " + std::to_string(s));
    ASSERT_EQ(a.is_terminal(s), b.is_terminal(s));
    EXPECT_EQ(a.state_name(s), b.state_name(s));
    EXPECT_EQ(a.render(s), b.render(s));
    if (a.is_terminal(s)) continue;
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(a.num_actions(s, i), b.num_actions(s, i));
      for (int k = 0; k < a.num_actions(s, i); ++k) {
        EXPECT_EQ(a.action_name(s, i, k), b.action_name(s, i, k));
      }
    }
    ForEachJointAction(a, s, [&](std::span<const int> joint) {
      a.outcomes(s, joint, out_a);
      b.outcomes(s, joint, out_b);
      ASSERT_EQ(out_a.size(), out_b.size());
      for (std::size_t k = 0; k < out_a.size(); ++k) ExpectSameOutcome(out_a[k], out_b[k], n);
      for (double u : ProbeUniforms(out_a)) {
        ExpectSameOutcome(a.sample(s, joint, u), b.sample(s, joint, u), n);
      }
    });
  }
}

void ExpectRoundTrip(const MarkovGame& game) {
  const GamePtr copy = GameFromDefinition(ToDefinition(game), "export");
  ExpectSameGame(game, *copy);
  ExpectSameGame(game, *GameFromText(ToText(game), "export.textproto"));
  EXPECT_EQ(GameHash(game), GameHash(*copy));
}

// ---- Export, round trips and hashes -------------------------------------------------

TEST(GameFile, Gg1SurvivesExportAndReload) { ExpectRoundTrip(*MakeGG1()); }

TEST(GameFile, Gg2SurvivesExportAndReload) {
  ExpectRoundTrip(*MakeGG2());
  ExpectRoundTrip(*MakeGG2(/*two_way=*/true));
}

TEST(GameFile, MatrixGamesSurviveExportAndReload) {
  for (const std::string& name : MatrixGameNames()) {
    SCOPED_TRACE(name);
    ExpectRoundTrip(*MakeMatrixGame(MatrixGameSpecByName(name)));
  }
}

TEST(GameFile, ChainExampleSurvivesExportAndReload) {
  ExpectRoundTrip(*LoadGameFile(kExamples + "chain.textproto"));
}

TEST(GameFile, ExportListsEveryJointActionInForEachJointActionOrder) {
  const GamePtr gg1 = MakeGG1();
  const proto::MarkovGameDef def = ToDefinition(*gg1);
  ASSERT_EQ(def.states_size(), gg1->num_states());
  std::int64_t transitions = 0;
  for (StateId s = 0; s < gg1->num_states(); ++s) {
    if (gg1->is_terminal(s)) continue;
    int t = 0;
    ForEachJointAction(*gg1, s, [&](std::span<const int> joint) {
      const auto& listed = def.states(s).transitions(t++).joint_action();
      EXPECT_TRUE(std::equal(joint.begin(), joint.end(), listed.begin(), listed.end()));
    });
    transitions += t;
  }
  EXPECT_EQ(transitions, 424) << "H&W count GG1's state-action tuples as 424";
}

// The committed example is generated; regenerate it after a deliberate GG1 change with
//   LAMAS_REGENERATE_EXAMPLES=1 ./game_file_test --gtest_filter='*CommittedGg1*'
TEST(GameFile, CommittedGg1ExampleEqualsTheExport) {
  const std::string path = kExamples + "gg1.textproto";
  const std::string exported = ToText(*MakeGG1());
  if (std::getenv("LAMAS_REGENERATE_EXAMPLES") != nullptr) {
    std::ofstream(path, std::ios::binary) << exported;
  }
  EXPECT_TRUE(ReadFile(path) == exported)
      << path << " differs from ToText(*MakeGG1()); regenerate it (see the comment above)";
}

TEST(GameFile, HashIsStableAndTellsGamesApart) {
  const std::string gg1 = GameHash(*MakeGG1());
  EXPECT_EQ(gg1.size(), 64u);
  EXPECT_EQ(gg1, GameHash(*MakeGG1()));
  EXPECT_EQ(gg1, GameHash(*LoadGameFile(kExamples + "gg1.textproto")));
  EXPECT_NE(gg1, GameHash(*MakeGG2()));
  EXPECT_NE(GameHash(*MakeGG2()), GameHash(*MakeGG2(/*two_way=*/true)));
  // Pinned: the encoding of a game must not drift between builds or releases.
  EXPECT_EQ(GameHash(*MakeMatrixGame(MatrixGameSpecByName("pd"))),
            "04cf69c2e5293a9c2a3b5e4ecb9f6cc0964dabe11af2a2be5b8555f9c144a406");
}

// GameHash hashes the definition a state at a time; it must equal the hash of the
// whole definition's deterministic encoding, for every kind of game and with
// the optional trailing field set.
TEST(GameFile, HashIsTheSha256OfTheWholeDefinitionsEncoding) {
  auto whole = [](const MarkovGame& game) { return Sha256Hex(DeterministicBytes(ToDefinition(game))); };
  std::vector<GamePtr> games = {MakeGG1(), MakeGG2(), MakeGG2(/*two_way=*/true),
                                LoadGameFile(kExamples + "chain.textproto"),
                                MakeCornerGrid(4, 3)};
  for (const std::string& name : MatrixGameNames()) games.push_back(MakeMatrixGame(MatrixGameSpecByName(name)));
  proto::MarkovGameDef random_starts = ToDefinition(*games[3]);
  random_starts.add_random_start_states(random_starts.start_state());
  games.push_back(GameFromDefinition(random_starts, "chain-with-random-starts"));
  ASSERT_EQ(ToDefinition(*games.back()).random_start_states_size(), 1);
  for (const GamePtr& game : games) {
    SCOPED_TRACE(game->name());
    EXPECT_EQ(GameHash(*game), whole(*game));
  }
}

// ---- Files and parse errors ----------------------------------------------------------

TEST(GameFile, ChainExampleLoadsAsAStochasticTwoGoalGame) {
  const GamePtr chain = LoadGameFile(kExamples + "chain.textproto");
  EXPECT_EQ(chain->name(), "chain");
  EXPECT_EQ(chain->num_agents(), 2);
  EXPECT_EQ(chain->num_states(), 5);
  EXPECT_EQ(chain->state_name(chain->start_state()), "c2");
  EXPECT_TRUE(chain->is_terminal(0));
  EXPECT_TRUE(chain->is_terminal(4));
  std::vector<Outcome> out;
  const int both_west[] = {0, 0};
  chain->outcomes(1, both_west, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].probability, 0.9);
  EXPECT_EQ(out[0].next, 0);
  EXPECT_TRUE(out[0].reached_goal(0));
  EXPECT_EQ(out[0].reward[0], 10);
  const Outcome stuck = chain->sample(1, both_west, 0.95);
  EXPECT_EQ(stuck.next, 1);
}

TEST(GameFile, ExamplesConformToTheMarkovGameContract) {
  ExpectConformingGame(*LoadGameFile(kExamples + "chain.textproto"), /*episodes=*/50, /*seed=*/3);
  ExpectConformingGame(*LoadGameFile(kExamples + "gg1.textproto"), /*episodes=*/20, /*seed=*/3);
}

TEST(GameFile, MissingFileNamesThePath) {
  const std::string message = UsageMessage([] { LoadGameFile("/nonexistent/x.textproto"); });
  EXPECT_NE(message.find("/nonexistent/x.textproto"), std::string::npos) << message;
}

TEST(GameFile, ParseErrorNamesFileLineAndColumn) {
  const std::string message = UsageMessage([] {
    GameFromText("name: \"x\"\nnum_agents: two\n", "bad.textproto");
  });
  EXPECT_EQ(message.rfind("bad.textproto:2:13: ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(GameFile, UnknownFieldIsAParseError) {
  const std::string message =
      UsageMessage([] { GameFromText("name: \"x\"\n  num_agent: 2\n", "bad.textproto"); });
  EXPECT_EQ(message.rfind("bad.textproto:2:", 0), 0u) << message;
  EXPECT_NE(message.find("num_agent"), std::string::npos) << message;
}

TEST(GameFile, EmptyNameTakesTheSourceStem) {
  proto::MarkovGameDef def = ToDefinition(*MakeMatrixGame(MatrixGameSpecByName("pd")));
  def.clear_name();
  EXPECT_EQ(GameFromDefinition(def, "dir/my_game.textproto")->name(), "my_game");
}

TEST(GameFile, TransitionsMayBeListedInAnyOrder) {
  const GamePtr pd = MakeMatrixGame(MatrixGameSpecByName("pd"));
  proto::MarkovGameDef def = ToDefinition(*pd);
  auto* transitions = def.mutable_states(0)->mutable_transitions();
  std::reverse(transitions->begin(), transitions->end());
  ExpectSameGame(*pd, *GameFromDefinition(def, "reversed"));
}

}  // namespace
}  // namespace lamas
