// One libFuzzer target; LAMAS_FUZZ_TARGET names its entry (fuzz_entries.hpp).
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const lamas::fuzz::FuzzEntry* entry = [] {
    const lamas::fuzz::FuzzEntry* found = lamas::fuzz::FindFuzzEntry(LAMAS_FUZZ_TARGET);
    if (!found) {
      std::fprintf(stderr, "no fuzz entry named %s\n", LAMAS_FUZZ_TARGET);
      std::abort();
    }
    return found;
  }();
  (void)entry->run({data, size});
  return 0;
}
