#include "tests/wire/bad_batches.hpp"

#include <limits>

#include "common/protocol/store_core.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

std::string KindName(BadKind kind) {
  switch (kind) {
    case BadKind::kUnknownAutomaton: return "unknown_automaton";
    case BadKind::kActionOutOfRange: return "action_out_of_range";
    case BadKind::kNaNBeta: return "nan_beta";
    case BadKind::kInfiniteBeta: return "infinite_beta";
    case BadKind::kBetaOutOfRange: return "beta_out_of_range";
    case BadKind::kWrongRun: return "wrong_run";
    case BadKind::kWrongGame: return "wrong_game";
    case BadKind::kOversized: return "oversized_batch";
    case BadKind::kEmpty: return "empty_batch";
    case BadKind::kFutureStep: return "future_step";
  }
  return "?";
}

std::string CounterName(BadKind kind) {
  switch (kind) {
    case BadKind::kNaNBeta:
    case BadKind::kInfiniteBeta: return "non_finite_beta";
    case BadKind::kFutureStep: return "malformed_batch";
    default: return KindName(kind);
  }
}

std::uint64_t RejectionsCounted(BadKind kind, const wire::ReinforcementBatch& batch) {
  switch (kind) {
    case BadKind::kUnknownAutomaton:
    case BadKind::kActionOutOfRange:
    case BadKind::kNaNBeta:
    case BadKind::kInfiniteBeta:
    case BadKind::kBetaOutOfRange: return batch.reinforcements().size();
    default: return 1;
  }
}

BadBatchMaker::BadBatchMaker(const RunSpec& spec, std::string source)
    : spec_(&spec), source_(std::move(source)), table_(*spec.game) {}

wire::Reinforcement BadBatchMaker::valid(std::uint64_t n) const {
  wire::Reinforcement r;
  const auto id = static_cast<AutomatonId>(n % static_cast<std::uint64_t>(table_.num_automata()));
  r.automaton(static_cast<std::uint32_t>(id));
  r.action(static_cast<std::uint8_t>(n % static_cast<std::uint64_t>(table_.num_actions(id))));
  r.beta(0.5);
  return r;
}

wire::ReinforcementBatch BadBatchMaker::make(BadKind kind, std::uint64_t n) {
  wire::ReinforcementBatch batch;
  batch.source(source_);
  batch.run_id(spec_->run_id);
  batch.game_hash(spec_->game_hash);
  batch.step(0);
  batch.batch(batches_++);
  auto& out = batch.reinforcements();
  const std::size_t count = kind == BadKind::kOversized ? BatchLimit(*spec_) + 1
                            : kind == BadKind::kEmpty   ? 0
                                                        : kReinforcementsPerBadBatch;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    wire::Reinforcement r = valid(n * count + i);
    switch (kind) {
      case BadKind::kUnknownAutomaton:
        r.automaton(spec_->total_automata + static_cast<std::uint32_t>((n + i) % 100000));
        break;
      case BadKind::kActionOutOfRange:
        r.action(static_cast<std::uint8_t>(table_.num_actions(static_cast<AutomatonId>(r.automaton())) + i % 200));
        break;
      case BadKind::kNaNBeta: r.beta(std::numeric_limits<double>::quiet_NaN()); break;
      case BadKind::kInfiniteBeta: r.beta(i % 2 ? inf : -inf); break;
      case BadKind::kBetaOutOfRange: r.beta(i % 2 ? 1.0 + 1e-12 + static_cast<double>(i) : -1e-12 - static_cast<double>(i)); break;
      default: break;
    }
    out.push_back(r);
  }
  if (kind == BadKind::kWrongRun) batch.run_id(spec_->run_id + 1 + n);
  if (kind == BadKind::kWrongGame) batch.game_hash(std::string(64, 'f'));
  if (kind == BadKind::kFutureStep) batch.step(std::numeric_limits<std::uint64_t>::max() - n);
  return batch;
}

}  // namespace lamas::net::testing
