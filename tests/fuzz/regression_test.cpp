// Every kept fuzz input, run through the same entry points as the libFuzzer
// targets in the ordinary build: the seed corpora (tests/fuzz/corpus/<entry>/)
// and the crash inputs found so far (tests/fuzz/regressions/<entry>/). An
// input passes when it is refused with a UsageError or accepted without any
// broken contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/fuzz_entries.hpp"

namespace lamas::fuzz {
namespace {

std::vector<std::filesystem::path> KeptInputs(const std::string& entry) {
  std::vector<std::filesystem::path> files;
  for (const char* kind : {"corpus", "regressions"}) {
    const std::filesystem::path dir = std::filesystem::path(LAMAS_SOURCE_DIR) / "tests/fuzz" / kind / entry;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& file : std::filesystem::directory_iterator(dir)) {
      if (file.is_regular_file()) files.push_back(file.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, KeptInputsAreRefusedOrAcceptedWithoutBreakingAContract) {
  const FuzzEntry* entry = FindFuzzEntry(GetParam());
  ASSERT_NE(entry, nullptr);
  const std::vector<std::filesystem::path> files = KeptInputs(GetParam());
  ASSERT_FALSE(files.empty()) << "no seed corpus for " << GetParam();
  int accepted = 0;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    try {
      accepted += entry->run(bytes) ? 1 : 0;
    } catch (const std::exception& e) {
      ADD_FAILURE() << file.string() << ": " << e.what();
    }
  }
  // The seeds are valid inputs: if none is accepted the harness checks nothing
  // (e.g. stale checkpoint seeds: rerun make_fuzz_seeds).
  EXPECT_GT(accepted, 0) << "no kept input of " << GetParam() << " was accepted";
}

INSTANTIATE_TEST_SUITE_P(Entries, FuzzRegression,
                         ::testing::Values("game_text", "game_definition", "grid_layout",
                                           "checkpoint"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace lamas::fuzz
