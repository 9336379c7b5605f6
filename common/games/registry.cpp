#include "common/games/registry.hpp"

#include <memory>

#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/matrix_games.hpp"
#include "common/games/text_file.hpp"

namespace lamas {
namespace {

GameEntry Matrix(const std::string& name, std::string summary) {
  return {name, std::move(summary), [name] { return MakeMatrixGame(MatrixGameSpecByName(name)); }};
}

GamePtr LoadGridFile(const std::string& path) {
  const std::string text = ReadTextFile(path);
  try {
    return std::make_shared<const GridGame>(ParseGridLayout(text));
  } catch (const UsageError& e) {
    throw UsageError(path + ": " + e.what());
  }
}

}  // namespace

void GameRegistry::add(GameEntry entry) {
  LAMAS_CHECK(find(entry.name) == nullptr, "duplicate game name '" + entry.name + "'");
  LAMAS_CHECK(static_cast<bool>(entry.make), "game '" + entry.name + "' has no factory");
  entries_.push_back(std::move(entry));
}

const GameEntry* GameRegistry::find(const std::string& name) const {
  for (const GameEntry& entry : entries_) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

void RegisterBuiltinGames(GameRegistry& registry) {
  registry.add({"gg1", "Hu & Wellman grid game 1: two agents cross a 3x3 grid to opposite corners",
                [] { return MakeGG1(); }});
  registry.add({"gg2",
                "Hu & Wellman grid game 2: one shared goal, Up from cells 0 and 2 succeeds w.p. 0.5",
                [] { return MakeGG2(); }});
  registry.add({"gg2-twoway",
                "GG2 with Greenwald & Hall's two-way barrier: Down into cells 0 and 2 also w.p. 0.5",
                [] { return MakeGG2(/*two_way=*/true); }});
  registry.add(Matrix("pd", "prisoner's dilemma, repeated: C/D, (3,3) (0,5) (5,0) (1,1)"));
  registry.add(Matrix("coordination", "pure coordination, repeated: 1 on the diagonal, 0 off it"));
  registry.add(Matrix("climbing",
                      "climbing game (Claus & Boutilier 1998): 3x3 identical payoffs, 11 beside -30"));
  registry.add(Matrix("pennies", "matching pennies, repeated: zero-sum +1/-1"));
}

const GameRegistry& BuiltinGames() {
  static const GameRegistry registry = [] {
    GameRegistry r;
    RegisterBuiltinGames(r);
    return r;
  }();
  return registry;
}

GamePtr LoadGame(const std::string& spec) {
  if (const GameEntry* entry = BuiltinGames().find(spec)) return entry->make();
  if (spec.ends_with(".textproto") || spec.ends_with(".pbtxt")) return LoadGameFile(spec);
  if (spec.ends_with(".grid")) return LoadGridFile(spec);
  std::string names;
  for (const GameEntry& entry : BuiltinGames().entries()) {
    if (!names.empty()) names += ", ";
    names += entry.name;
  }
  throw UsageError("unknown game '" + spec + "': expected one of " + names +
                   " or a .textproto/.grid file");
}

}  // namespace lamas
