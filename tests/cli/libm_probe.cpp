// Prints the SHA-256 of glibc's log2 and pow over fixed inputs: the test
// LamasCli.TableHashIsTheSameWhenGlibcMayNotUseFmaOrAvx2 runs it with and
// without GLIBC_TUNABLES to see that the tunable changes glibc's maths here.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/core/sha256.hpp"

int main() {
  std::vector<double> values;
  std::uint64_t state = 7;
  for (int i = 0; i < 200'000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double x = static_cast<double>((state >> 11) + 1) * 0x1p-53;  // (0, 1]
    volatile double in = x;  // calls at run time, through the dispatch glibc chose
    values.push_back(std::log2(in));
    values.push_back(std::pow(1.0 + in, 1.0 + 4.0 * in));
  }
  lamas::Sha256 sha;
  sha.update_doubles(values);
  std::printf("%s\n", sha.hex_digest().c_str());
}
