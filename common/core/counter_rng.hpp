// File: counter_rng.hpp
// Counter-based randomness (design S7): every draw is a pure function of
// (seed, run, step, stream, state, agent). Results then do not depend on thread
// count, process count, or which process computed a draw, so a replaced walker
// recomputes exactly the draws of the one that died.
//
// The mixer is a chain of SplitMix64/Murmur3 finalisers over the key words; each
// word is absorbed with a distinct odd multiplier so permuted keys differ.
//
// Example:
//   CounterRng rng(/*seed=*/1, /*run=*/0);
//   double u = rng.uniform(step, Stream::kActionSelection, state, agent);
#pragma once

#include <cstdint>

namespace lamas {

// Independent purposes of randomness; never reuse a value for two purposes.
enum class Stream : std::uint32_t {
  kActionSelection = 1,
  kTransition = 2,
  kDummyPlacement = 3,
  kStartState = 4,
  kWalkerRestart = 5,
  kExploration = 6,  // baselines: epsilon-greedy and uniform exploration
  kBaseline = 7,     // baselines: any other draw
};

constexpr std::uint64_t Mix64(std::uint64_t z) {
  z ^= z >> 30;
  z *= 0xbf58476d1ce4e5b9ull;
  z ^= z >> 27;
  z *= 0x94d049bb133111ebull;
  z ^= z >> 31;
  return z;
}

// The draws of one (step, stream, agent) for any state: the part of the mix that
// does not depend on the state, computed once (CounterRng::key). A key's
// uniform(state) is bit-identical to CounterRng::uniform(step, stream, state, agent).
class DrawKey {
 public:
  DrawKey() = default;
  explicit DrawKey(std::uint64_t h) : h_(h) {}
  std::uint64_t bits(std::int64_t state) const {
    return Mix64(h_ ^ static_cast<std::uint64_t>(state + 1) * 0x8ebc6af09c88c6e3ull);
  }
  double uniform(std::int64_t state) const { return static_cast<double>(bits(state) >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t h_ = 0;
};

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t run)
      : base_(Mix64(Mix64(seed * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull) ^
                    (run * 0xd6e8feb86659fd93ull))) {}

  DrawKey key(std::uint64_t step, Stream stream, int agent) const {
    const std::uint64_t h = Mix64(base_ ^ (step * 0xa0761d6478bd642full));
    return DrawKey(Mix64(h ^ ((static_cast<std::uint64_t>(stream) << 32) ^
                              static_cast<std::uint32_t>(agent + 1)) * 0xe7037ed1a0b428dbull));
  }

  std::uint64_t bits(std::uint64_t step, Stream stream, std::int64_t state, int agent) const {
    return key(step, stream, agent).bits(state);
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform(std::uint64_t step, Stream stream, std::int64_t state, int agent) const {
    return key(step, stream, agent).uniform(state);
  }

  // Uniform integer in [0, n), n > 0 (multiply-shift; bias below 2^-32 for n < 2^32).
  std::uint64_t below(std::uint64_t n, std::uint64_t step, Stream stream, std::int64_t state,
                      int agent) const {
    __extension__ using Wide = unsigned __int128;
    return static_cast<std::uint64_t>((static_cast<Wide>(bits(step, stream, state, agent)) * n) >> 64);
  }

 private:
  std::uint64_t base_;
};

}  // namespace lamas
