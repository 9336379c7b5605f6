#include "common/automata/entropy.hpp"

#include <array>

namespace lamas::internal {

const double* TinyEntropyTerms() {
  static const std::array<double, kTinyEntropyUnits> terms = [] {
    std::array<double, kTinyEntropyUnits> t{};
    for (std::uint64_t units = 1; units < kTinyEntropyUnits; ++units) {
      // volatile: the very multiplication of XLog2X's other branch, at run time.
      volatile double x = std::bit_cast<double>(units);
      t[units] = x * Log2(x);
    }
    return t;
  }();
  return terms.data();
}

}  // namespace lamas::internal
