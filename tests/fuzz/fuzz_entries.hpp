// File: fuzz_entries.hpp
// The entry points shared by the libFuzzer targets (built with clang and
// LAMAS_FUZZ=ON) and by fuzz_regression_test (always built), so every crash
// input kept in tests/fuzz/regressions/ and every seed in tests/fuzz/corpus/
// stays tested in the ordinary gcc build. Each entry feeds bytes to one edge of
// lamas and treats UsageError as the normal refusal; anything else escaping
// (ContractViolation, FuzzFinding, a crash, a sanitizer report) is a finding.
// Beyond "no crash", accepted input must yield an object that keeps its
// contracts (e.g. a game's outcome probabilities sum to 1 and it survives an
// export round trip; a checkpoint that validates restores bit-exactly).
//
//   entries  game_text        GameFromText (protobuf text + validation)
//            game_definition  MarkovGameDef::ParseFromArray + GameFromDefinition (the wire path)
//            grid_layout      ParseGridLayout (+ GridGame when small)
//            checkpoint       DecodeCheckpoint + ValidateAgainst a GG1 table + RestoreTable
//
// Example:
//   FindFuzzEntry("game_text")->run(bytes);   // throws FuzzFinding on a broken contract
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace lamas::fuzz {

// Accepted input that breaks a promise of the code under test.
class FuzzFinding : public std::logic_error {
 public:
  explicit FuzzFinding(const std::string& what) : std::logic_error(what) {}
};

struct FuzzEntry {
  const char* name;
  // True when the input was accepted (and then checked), false when refused.
  bool (*run)(std::span<const std::uint8_t> bytes);
};

const std::vector<FuzzEntry>& FuzzEntries();
const FuzzEntry* FindFuzzEntry(const std::string& name);

}  // namespace lamas::fuzz
