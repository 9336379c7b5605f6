// File: sim_rng.hpp
// The simulator's own randomness: one seeded xoshiro256** stream per schedule
// (and per purpose, split from it), so a schedule is a pure function of its
// seed. It never touches the learning's counter-based randomness (design S7):
// the fault plan decides *when* things happen, the run decides *what*.
//
//   SimRng rng(seed);
//   if (rng.chance(0.01)) Drop();
//   const Time delay = rng.between(Us(100), Us(900));
#pragma once

#include <cstdint>

#include "common/core/counter_rng.hpp"
#include "common/protocol/role.hpp"

namespace lamas::sim {

class SimRng {
 public:
  explicit SimRng(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (std::uint64_t& word : s_) word = Mix64(z += 0x9e3779b97f4a7c15ull);
  }

  std::uint64_t next() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  // An independent stream for another purpose.
  SimRng split() { return SimRng(next()); }

  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return p > 0 && uniform() < p; }
  // Uniform integer in [0, n), n > 0.
  std::uint64_t below(std::uint64_t n) {
    __extension__ using Wide = unsigned __int128;
    return static_cast<std::uint64_t>((static_cast<Wide>(next()) * n) >> 64);
  }
  // Uniform in [lo, hi].
  protocol::Time between(protocol::Time lo, protocol::Time hi) {
    if (hi <= lo) return lo;
    return lo + protocol::Time(static_cast<std::int64_t>(below(static_cast<std::uint64_t>((hi - lo).count()) + 1)));
  }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace lamas::sim
