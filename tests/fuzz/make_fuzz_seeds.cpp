// Writes the generated part of the seed corpora (tests/fuzz/corpus/<entry>/):
// binary MarkovGameDef encodings and GG1 checkpoints, which cannot be written by
// hand. Text seeds (game files, grid layouts) are kept as files. Run
//   build/bin/make_fuzz_seeds tests/fuzz/corpus
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/registry.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/proto/markov_game.pb.h"

namespace {

void Write(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds CORPUS_DIR\n");
    return lamas::kUsageExitCode;
  }
  const std::filesystem::path root = argv[1];
  for (const char* name : {"chain", "pd", "climbing", "pennies"}) {
    const std::string spec =
        std::string(name) == "chain" ? "common/games/examples/chain.textproto" : name;
    const lamas::GamePtr game = lamas::LoadGame(spec);
    Write(root / "game_definition" / (std::string(name) + ".bin"),
          lamas::ToDefinition(*game).SerializeAsString());
    if (std::string(name) != "chain") {
      Write(root / "game_text" / (std::string(name) + ".textproto"), lamas::ToText(*game));
    }
  }
  const lamas::GamePtr gg1 = lamas::MakeGG1();
  lamas::ProbabilityTable table(*gg1);
  table.update(0, 1, 0.25, lamas::LinearScheme::RewardInaction(0.05));
  lamas::proto::StoreCheckpoint checkpoint = lamas::CheckpointFromTable(table, lamas::GameHash(*gg1));
  checkpoint.set_step(12);
  checkpoint.add_dummy_positions(3);
  checkpoint.add_episodes()->add_reward(100);
  // First byte even: a whole file; odd: a bare payload (see fuzz_entries.cpp).
  Write(root / "checkpoint" / "gg1_file.bin", '\0' + lamas::EncodeCheckpoint(checkpoint));
  Write(root / "checkpoint" / "gg1_payload.bin", '\1' + checkpoint.SerializeAsString());
  return 0;
}
