#include "common/games/registry.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "common/core/error.hpp"
#include "common/games/grid_game.hpp"
#include "tests/games/conformance.hpp"

namespace lamas {
namespace {

const std::string kExamples = std::string(LAMAS_SOURCE_DIR) + "/common/games/examples/";

std::string UsageMessage(const std::string& spec) {
  try {
    LoadGame(spec);
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "LoadGame('" << spec << "') did not throw";
  return "";
}

TEST(GameRegistry, ListsTheBuiltinsInOrderEachWithASummary) {
  std::vector<std::string> names;
  for (const GameEntry& entry : BuiltinGames().entries()) {
    names.push_back(entry.name);
    EXPECT_FALSE(entry.summary.empty()) << entry.name;
    EXPECT_EQ(entry.summary.find('\n'), std::string::npos) << entry.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"gg1", "gg2", "gg2-twoway", "pd", "coordination",
                                             "climbing", "pennies"}));
}

TEST(GameRegistry, LoadGameResolvesEveryBuiltinToAGameOfThatName) {
  for (const GameEntry& entry : BuiltinGames().entries()) {
    const GamePtr game = LoadGame(entry.name);
    ASSERT_NE(game, nullptr) << entry.name;
    EXPECT_EQ(game->name(), entry.name);
  }
}

TEST(GameRegistry, Gg2TwowayDiffersFromGg2) {
  const GamePtr gg2_game = LoadGame("gg2");
  const GamePtr twoway_game = LoadGame("gg2-twoway");
  const auto* gg2 = dynamic_cast<const GridGame*>(gg2_game.get());
  const auto* twoway = dynamic_cast<const GridGame*>(twoway_game.get());
  ASSERT_NE(gg2, nullptr);
  ASSERT_NE(twoway, nullptr);
  EXPECT_FALSE(gg2->spec().two_way_barrier);
  EXPECT_TRUE(twoway->spec().two_way_barrier);
}

TEST(GameRegistry, LoadGameReadsTheTextprotoExamples) {
  EXPECT_EQ(LoadGame(kExamples + "chain.textproto")->name(), "chain");
  EXPECT_EQ(LoadGame(kExamples + "gg1.textproto")->name(), "gg1");
}

TEST(GameRegistry, LoadGameReadsTheGridExample) {
  const GamePtr corridor = LoadGame(kExamples + "corridor5x5.grid");
  const auto* grid = dynamic_cast<const GridGame*>(corridor.get());
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->name(), "corridor5x5");
  EXPECT_EQ(grid->spec().width, 5);
  EXPECT_EQ(grid->spec().height, 5);
  EXPECT_EQ(grid->num_agents(), 3);
  int walls = 0, barriers = 0;
  for (bool w : grid->spec().walls) walls += w;
  for (bool b : grid->spec().barriers) barriers += b;
  EXPECT_EQ(walls, 5);
  EXPECT_EQ(barriers, 1);
}

TEST(GameRegistry, ExampleFilesConformToTheMarkovGameContract) {
  ExpectConformingGame(*LoadGame(kExamples + "chain.textproto"), /*episodes=*/50, /*seed=*/11);
  ExpectConformingGame(*LoadGame(kExamples + "corridor5x5.grid"), /*episodes=*/10, /*seed=*/11);
}

TEST(GameRegistry, UnknownNameIsRejectedWithTheListOfNames) {
  EXPECT_EQ(UsageMessage("gg3"),
            "unknown game 'gg3': expected one of gg1, gg2, gg2-twoway, pd, coordination, "
            "climbing, pennies or a .textproto/.grid file");
}

TEST(GameRegistry, MissingFilesAreNamed) {
  for (const std::string spec : {"/nonexistent/a.textproto", "/nonexistent/a.pbtxt",
                                 "/nonexistent/a.grid"}) {
    EXPECT_NE(UsageMessage(spec).find(spec), std::string::npos) << spec;
  }
}

TEST(GameRegistry, GridLayoutErrorsNameTheFile) {
  const std::string path = ::testing::TempDir() + "registry_test_bad.grid";
  std::ofstream(path) << "name: bad\nA  .  Z\n";
  const std::string message = UsageMessage(path);
  std::remove(path.c_str());
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
}

TEST(GameRegistry, DuplicateNameIsAContractViolation) {
  GameRegistry registry;
  RegisterBuiltinGames(registry);
  EXPECT_THROW(registry.add({"pd", "again", [] { return LoadGame("pd"); }}), ContractViolation);
}

}  // namespace
}  // namespace lamas
