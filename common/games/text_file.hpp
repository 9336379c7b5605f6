// File: text_file.hpp
// Reads a whole user-named file (a game file or a grid layout) for the game
// loaders; a missing or unreadable file is a UsageError naming the path.
//
// Example:
//   const std::string text = ReadTextFile("common/games/examples/corridor5x5.grid");
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/core/error.hpp"

namespace lamas {

inline std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw UsageError("game file '" + path + "': no such file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("game file '" + path + "': cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UsageError("game file '" + path + "': cannot be read");
  return text.str();
}

}  // namespace lamas
