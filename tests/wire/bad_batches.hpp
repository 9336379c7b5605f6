// File: bad_batches.hpp
// The kinds of bad reinforcement batch a hostile participant sends the store
// (issue 5, design section 4), how to build each from the run it attacks, and
// which StoreStats counter must count it. Each builder gets a running counter
// so repeated batches vary (different automata, signs, sizes).
//
//   BadBatchMaker maker(spec, "hostile-1");
//   wire::ReinforcementBatch batch = maker.make(BadKind::kNonFiniteBeta, i);
//   expected[Counter(BadKind::kNonFiniteBeta)] += RejectionsCounted(kind, batch);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/automata/probability_table.hpp"
#include "common/protocol/run_spec.hpp"
#include "lamas_wire.h"

namespace lamas::net::testing {

enum class BadKind {
  kUnknownAutomaton,   // automaton index past the table
  kActionOutOfRange,   // action >= the automaton's action count
  kNaNBeta,
  kInfiniteBeta,       // +inf and -inf
  kBetaOutOfRange,     // finite but outside [0, 1]
  kWrongRun,           // another run id, valid content
  kWrongGame,          // another game hash, valid content
  kOversized,          // BatchLimit + 1 valid reinforcements
  kEmpty,
  kFutureStep,         // lockstep: a step the store has not opened, valid content
};

inline constexpr int kBadKindCount = 10;
inline constexpr int kReinforcementsPerBadBatch = 32;

// The kind's name, which is also the StoreStats counter (rejected_<name>)
// that counts it, except NaN/inf (non_finite_beta) and future steps (malformed_batch).
std::string KindName(BadKind kind);
std::string CounterName(BadKind kind);
// How much the kind's counter grows when the store rejects `batch`:
// per reinforcement for content checks, per batch for header checks.
std::uint64_t RejectionsCounted(BadKind kind, const wire::ReinforcementBatch& batch);

class BadBatchMaker {
 public:
  BadBatchMaker(const protocol::RunSpec& spec, std::string source);
  wire::ReinforcementBatch make(BadKind kind, std::uint64_t n);

 private:
  wire::Reinforcement valid(std::uint64_t n) const;

  const protocol::RunSpec* spec_;
  std::string source_;
  ProbabilityTable table_;  // only its layout (action counts) is used
  std::uint64_t batches_ = 0;
};

}  // namespace lamas::net::testing
