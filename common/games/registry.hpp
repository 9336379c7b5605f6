// File: registry.hpp
// Explicit game registry (no static self-registration): RegisterBuiltinGames fills
// it; LoadGame resolves a user's --game value.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas {

struct GameEntry {
  std::string name;
  std::string summary;
  std::function<GamePtr()> make;
};

class GameRegistry {
 public:
  void add(GameEntry entry);  // a duplicate name is a contract violation
  const GameEntry* find(const std::string& name) const;
  const std::vector<GameEntry>& entries() const { return entries_; }

 private:
  std::vector<GameEntry> entries_;
};

void RegisterBuiltinGames(GameRegistry& registry);
const GameRegistry& BuiltinGames();

// A built-in name (gg1, gg2, gg2-twoway, pd, coordination, climbing, pennies), a
// protobuf text file (*.textproto, *.pbtxt), or a grid layout file (*.grid).
// Throws UsageError listing the valid names when nothing matches.
GamePtr LoadGame(const std::string& spec);

}  // namespace lamas
