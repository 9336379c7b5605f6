#include "common/games/grid_games.hpp"

#include <memory>

#include "common/games/grid_game.hpp"

namespace lamas {

// Hu & Wellman (2003), Fig. 5: agent 1 (A) crosses to cell 8 (a), agent 2 (B) to 6 (b).
const char kGG1Layout[] =
    "// Hu & Wellman (2003) Grid Game 1: the agents cross to the opposite upper corners.\n"
    "name: gg1\n"
    "b   .   a\n"
    ".   .   .\n"
    "A   .   B\n";

// Both goals on cell 7; Up out of cells 0 and 2 succeeds with probability 0.5.
const char kGG2Layout[] =
    "// Hu & Wellman (2003) Grid Game 2: one shared goal behind two barriers.\n"
    "name: gg2\n"
    ".   ab  .\n"
    ".   .   .\n"
    "A^  .   B^\n";

GamePtr MakeGG1() { return std::make_shared<const GridGame>(ParseGridLayout(kGG1Layout)); }

GamePtr MakeGG2(bool two_way) {
  GridSpec spec = ParseGridLayout(kGG2Layout);
  if (two_way) {
    spec.two_way_barrier = true;
    spec.name = "gg2-twoway";
  }
  return std::make_shared<const GridGame>(std::move(spec));
}

}  // namespace lamas
