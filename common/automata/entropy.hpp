// File: entropy.hpp
// Shannon entropy of an automaton's action-probability vector in bits (seed paper
// Eqs. 9, 12, 14; design S3, S9). Local entropy H(s) is maximal, log2(r), for the
// uniform vector and 0 for a unit vector; general entropy is the mean local
// entropy over all automata.
#pragma once

#include <cmath>
#include <span>

namespace lamas {

inline double EntropyBits(std::span<const double> p) {
  double h = 0.0;
  for (double q : p) {
    if (q > 0.0) h -= q * std::log2(q);
  }
  return h;
}

inline double MaxEntropyBits(int num_actions) { return std::log2(static_cast<double>(num_actions)); }

}  // namespace lamas
