// The hand-written limits of the engine (issue 12, target 1), compiled with
// -march=native (tests/bench/CMakeLists.txt): loops built for this machine.
// Their numbers are not results and are never compared with the engine's.
//
// * BM_HandWrittenLaLoop: only the arithmetic of one LA update, with nothing of
//   the engine around it -- the S-model L_R-I update of a 4-action automaton
//   (Eq. 7), the refresh of its entropy (Eq. 9, std::log2) and the Eq. (13)
//   signal read from another automaton's entropy with K = 1, over GG1's 114
//   automata (57 non-terminal states x 2 agents); the chosen action and the
//   next automaton come from a xorshift. Its automata never converge.
// * BM_HandWrittenLaStep: the whole LA work of the engine's synchronous step on
//   GG1 with a group on every non-terminal state, written tight: each agent's
//   action drawn from its automaton with the counter-based draw of design S7,
//   the deterministic move looked up in a table built before timing, the
//   Eq. (13) signal from the start-of-step entropies, then the 114 updates with
//   their entropy refresh. Each automaton has its agent's legal actions in its
//   cell (2 in a corner, 3 on an edge, 4 in the middle), as the engine's. Its
//   automata learn, as the engine's do, and start afresh every kStepsPerRun
//   steps (what one run of 1000 GG1 episodes takes). (Until 21 Dec 2026 it gave
//   every automaton 4 actions, the missing ones a zero signal: other work.)
// * BM_HandWrittenLaStepExactTiny: the same loop with the engine's own
//   arithmetic -- the integer products for subnormals (subnormal.hpp), the
//   portable Log2 (portable_math.hpp) in XLog2X, the skip of an update
//   proved to change nothing (s_model.hpp), and beta = 0 where the next
//   state's entropy is subnormal (la_learner.cpp) -- so the engine's doubles:
//   the limit for runs long enough to converge, under the rule that results
//   do not depend on the CPU (glibc's std::log2 does).
//
// Run: scripts/bench_ratio.py (the ratio of `lamas train` to these),
// or build/bin/lamas_bench --benchmark_filter=HandWritten
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/automata/entropy.hpp"
#include "common/automata/reinforcement.hpp"
#include "common/automata/s_model.hpp"
#include "common/automata/subnormal.hpp"
#include "common/core/counter_rng.hpp"
#include "common/games/grid_games.hpp"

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

// GG1's moves as a table over automaton slots: for slot s and joint action
// (a0, a1), the next slot (-1 when terminal) and each agent's signal inputs;
// and each automaton's action count (2 in a corner, 3 on an edge, 4 in the
// middle of the 3x3 grid), which every loop over an automaton's actions uses.
struct MoveTable {
  struct Move {
    int next = -1;
    std::array<bool, 2> goal{};
    std::array<double, 2> rn{};
  };
  std::vector<Move> moves;   // slot * 16 + a0 * 4 + a1, for the legal actions only
  std::vector<int> actions;  // per automaton (slot * 2 + agent)
  int slots = 0;
};

MoveTable BuildGG1Moves() {
  const lamas::GamePtr game = lamas::MakeGG1();
  std::vector<int> slot_of(game->num_states(), -1);
  std::vector<lamas::StateId> state_of;
  for (lamas::StateId s = 0; s < game->num_states(); ++s) {
    if (game->is_terminal(s)) continue;
    slot_of[s] = static_cast<int>(state_of.size());
    state_of.push_back(s);
  }
  MoveTable table;
  table.slots = static_cast<int>(state_of.size());
  table.moves.resize(static_cast<std::size_t>(table.slots) * 16);
  for (int slot = 0; slot < table.slots; ++slot) {
    for (int i = 0; i < 2; ++i) table.actions.push_back(game->num_actions(state_of[slot], i));
    for (int a0 = 0; a0 < game->num_actions(state_of[slot], 0); ++a0) {
      for (int a1 = 0; a1 < game->num_actions(state_of[slot], 1); ++a1) {
        const int joint[2] = {a0, a1};
        const lamas::Outcome o = game->sample(state_of[slot], joint, 0.0);
        MoveTable::Move& m = table.moves[slot * 16 + a0 * 4 + a1];
        m.next = slot_of[o.next];
        for (int i = 0; i < 2; ++i) {
          const lamas::RewardBounds b = game->reward_bounds(i);
          m.goal[i] = o.reached_goal(i);
          m.rn[i] = (b.max - o.reward[i]) / (b.max - b.min);
        }
      }
    }
  }
  return table;
}

// t * x and x log2 x: kExactTiny, the engine's arithmetic (exact subnormals,
// the portable Log2); otherwise the FPU's and glibc's.
template <bool kExactTiny>
double Times(double t, double x) {
  return kExactTiny ? lamas::TimesExactly(t, x) : t * x;
}
template <bool kExactTiny>
double XLog2X(double x) {
  return kExactTiny ? lamas::internal::XLog2X(x) : x * std::log2(x);
}

// One L_R-I update of an automaton of R actions and its entropy, written for R
// (kExactTiny: with the engine's skip of a proved fixed point).
template <bool kExactTiny, int R>
void UpdateTight(double* q, int chosen, double beta, double& entropy) {
  const double reward = kA * (1.0 - beta);
  // The engine's proof that an update changes nothing (a certain chosen
  // action, the others subnormal fixed points): skipped, entropy kept.
  if (kExactTiny && lamas::internal::RewardInactionKeeps(q, R, chosen, reward)) return;
  double sum = 0.0;
  for (int j = 0; j < R; ++j) {
    q[j] += j == chosen ? reward * (1.0 - q[j]) : -Times<kExactTiny>(q[j], reward);
    sum += q[j];
  }
  if (!kExactTiny || sum != 1.0) {  // q * (1 / 1) == q
    const double inverse = 1.0 / sum;
    for (int j = 0; j < R; ++j) q[j] = Times<kExactTiny>(q[j], inverse);
  }
  double h = 0.0;
  for (int j = 0; j < R; ++j) {
    if (q[j] > 0.0) h -= XLog2X<kExactTiny>(q[j]);
  }
  entropy = h;
}

// Steps before the automata start afresh (the benchmark's argument): 13,000 was
// taken for one run of 1000 GG1 episodes; `lamas train --game gg1 --episodes
// 1000` in fact averages about 26,500 steps per run (episodes lengthen when
// runs lock in), and from about 20,000 updates on the losing probabilities
// fall into the subnormal range, where the FPU slows down.
// kExactTiny: the same loop with the engine's exact integer arithmetic for
// subnormal probabilities and entropies (common/automata/subnormal.hpp), at
// the speed the FPU has on normal numbers, the engine's portable Log2, and
// its division of Eq. (13) by log2(3) (EntropyScale::divide); otherwise glibc's
// log2 and the FPU's division.
template <bool kExactTiny>
void HandWrittenLaStep(benchmark::State& state) {
  const auto kStepsPerRun = static_cast<std::uint64_t>(state.range(0));
  const MoveTable moves = BuildGG1Moves();
  const int automata = moves.slots * 2;
  const lamas::EntropyScale scale(/*K=*/1.0);  // Hmax(r) = log2(r), Eq. (13)'s divisor
  std::array<double, kActions + 1> hmax{};
  for (int r = 2; r <= kActions; ++r) hmax[r] = std::log2(static_cast<double>(r));
  const auto divide = [&](double x, int r) {
    return kExactTiny ? scale.divide(x, r) : x / hmax[r];
  };
  std::vector<double> p(static_cast<std::size_t>(automata) * kActions);  // stride kActions
  std::vector<double> entropy(automata);
  std::vector<int> chosen(automata);
  std::vector<double> beta(automata);
  const lamas::CounterRng rng(/*seed=*/1, /*run=*/0);
  std::uint64_t step = 0;
  std::int64_t updates = 0;
  for (auto _ : state) {
    if (step % kStepsPerRun == 0) {
      for (int id = 0; id < automata; ++id) {
        const int r = moves.actions[id];
        std::fill_n(p.begin() + id * kActions, r, 1.0 / r);
        entropy[id] = kExactTiny ? lamas::MaxEntropyBits(r) : std::log2(static_cast<double>(r));
      }
    }
    const lamas::DrawKey key[2] = {rng.key(step, lamas::Stream::kActionSelection, 0),
                                   rng.key(step, lamas::Stream::kActionSelection, 1)};
    for (int slot = 0; slot < moves.slots; ++slot) {
      int joint[2];
      for (int i = 0; i < 2; ++i) {
        const double* q = p.data() + (slot * 2 + i) * kActions;
        const int last = moves.actions[slot * 2 + i] - 1;
        const double u = key[i].uniform(slot + 1);
        double cumulative = q[0];
        int a = 0;
        while (a < last && u >= cumulative) cumulative += q[++a];
        joint[i] = a;
      }
      const MoveTable::Move& m = moves.moves[slot * 16 + joint[0] * 4 + joint[1]];
      for (int i = 0; i < 2; ++i) {
        double b = 0.0;
        if (!m.goal[i] && m.next < 0) {
          b = m.rn[i];
        } else if (!m.goal[i]) {
          const double h = entropy[m.next * 2 + i];
          // The engine's L_R-I shortcut: a subnormal entropy gives a signal
          // that 1 - beta rounds away, so beta = 0 (la_learner.cpp).
          if (!kExactTiny || !lamas::internal::IsTinyNonNegative(h)) {
            b = divide(Times<kExactTiny>(h, m.rn[i]), moves.actions[m.next * 2 + i]);
          }
        }
        b = b > 1.0 ? 1.0 : b;
        chosen[slot * 2 + i] = joint[i];
        beta[slot * 2 + i] = b;
      }
    }
    for (int id = 0; id < automata; ++id) {
      double* q = p.data() + id * kActions;
      switch (moves.actions[id]) {
        case 2:
          UpdateTight<kExactTiny, 2>(q, chosen[id], beta[id], entropy[id]);
          break;
        case 3:
          UpdateTight<kExactTiny, 3>(q, chosen[id], beta[id], entropy[id]);
          break;
        default:
          UpdateTight<kExactTiny, 4>(q, chosen[id], beta[id], entropy[id]);
          break;
      }
    }
    updates += automata;
    ++step;
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["la_updates_per_second"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
void BM_HandWrittenLaStep(benchmark::State& state) { HandWrittenLaStep<false>(state); }
BENCHMARK(BM_HandWrittenLaStep)->Arg(13000)->Arg(26500)->MinTime(0.5);
void BM_HandWrittenLaStepExactTiny(benchmark::State& state) { HandWrittenLaStep<true>(state); }
BENCHMARK(BM_HandWrittenLaStepExactTiny)->Arg(13000)->Arg(26500)->MinTime(0.5);

}  // namespace
