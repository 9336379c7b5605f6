// The hand-written limit of the engine (issue 12, target 1): a tight loop doing
// only the learning-automata work of one LA update, with nothing of the engine
// around it -- the S-model L_R-I update of a 4-action automaton (Eq. 7), the
// refresh of its entropy (Eq. 9, std::log2) and the Eq. (13) signal read from
// another automaton's entropy with K = 1. It runs over GG1's 114 automata
// (57 non-terminal states x 2 agents), the chosen action and the next
// automaton drawn by a xorshift. This file is compiled with -march=native
// (tests/bench/CMakeLists.txt): the limit is the loop built for this machine.
// Its numbers are not results and are never compared with the engine's.
//
// Run: scripts/bench_ratio.py (the ratio to BM_TrainGG1ProposedMaxDummies),
// or build/bin/lamas_bench --benchmark_filter=HandWritten
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace {

constexpr int kAutomata = 114;
constexpr int kActions = 4;
constexpr double kA = 0.05;                   // L_R-I reward parameter
constexpr double kMaxEntropy = 2.0;           // log2(4)^K, K = 1
constexpr double kRewardSignal = 100.0 / 101.0;  // rn of GG1's 0 reward

struct Table {
  std::array<double, kAutomata * kActions> p;
  std::array<double, kAutomata> entropy;
};

void BM_HandWrittenLaLoop(benchmark::State& state) {
  Table table;
  table.p.fill(1.0 / kActions);
  table.entropy.fill(kMaxEntropy);
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  std::int64_t updates = 0;
  for (auto _ : state) {
    for (int id = 0; id < kAutomata; ++id) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      const int chosen = static_cast<int>(x & 3);
      const int next = static_cast<int>((x >> 8) % kAutomata);
      // Eq. (13): beta = rn * H(s') / Hmax^K, clamped to [0, 1].
      double beta = kRewardSignal * table.entropy[next] / kMaxEntropy;
      beta = beta > 1.0 ? 1.0 : beta;
      // Eq. (7), L_R-I: the chosen action gains, the others shrink; renormalised.
      double* p = table.p.data() + id * kActions;
      const double reward = kA * (1.0 - beta);
      double sum = 0.0;
      for (int j = 0; j < kActions; ++j) {
        const double q = j == chosen ? p[j] + reward * (1.0 - p[j]) : p[j] - reward * p[j];
        p[j] = q;
        sum += q;
      }
      const double inverse = 1.0 / sum;
      double h = 0.0;
      for (int j = 0; j < kActions; ++j) {
        p[j] *= inverse;
        if (p[j] > 0.0) h -= p[j] * std::log2(p[j]);
      }
      table.entropy[id] = h;
    }
    updates += kAutomata;
    benchmark::DoNotOptimize(table);
  }
  state.counters["la_updates_per_second"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HandWrittenLaLoop)->MinTime(0.5);

}  // namespace
