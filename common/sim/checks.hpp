// File: checks.hpp
// The invariants of design section 4 as the simulator checks them, each a
// small ledger fed by what the simulator sees and saying what is wrong ("" =
// nothing):
//   TableViolation     every probability finite, in [0, 1], each vector
//                      summing to 1 within 1e-9
//   BatchLedger        the distinct valid reinforcements delivered to the store
//                      from this run's writers: the most it may have applied
//   AssignmentLedger   a walker publishes updates only of the dummy states of
//                      the latest assignment delivered to it
//   ReportLedger       every episode reported exactly once (one content per
//                      episode; a repeated identical report is the same one)
//   MetricsMismatch    a lockstep run's episodes equal the in-process run's
#pragma once

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/automata/probability_table.hpp"
#include "common/protocol/role.hpp"
#include "common/protocol/run_spec.hpp"

namespace lamas::sim {

std::string TableViolation(const ProbabilityTable& table);
// Only the automata `ids` (cheap checks after a delivery).
std::string TableViolation(const ProbabilityTable& table, const std::vector<std::uint32_t>& ids);

class BatchLedger {
 public:
  explicit BatchLedger(const protocol::RunSpec& spec, const ProbabilityTable& layout)
      : spec_(&spec), layout_(&layout) {}
  // A batch reached the store: counts its valid reinforcements once per (writer, batch).
  void delivered(protocol::WriterId writer, const wire::ReinforcementBatch& batch);
  std::uint64_t bound() const { return bound_; }

 private:
  struct Hash {
    std::size_t operator()(const std::pair<protocol::WriterId, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>()(p.first * 0x9e3779b97f4a7c15ull ^ p.second);
    }
  };
  const protocol::RunSpec* spec_;
  const ProbabilityTable* layout_;
  std::unordered_set<std::pair<protocol::WriterId, std::uint64_t>, Hash> seen_;
  std::uint64_t bound_ = 0;
};

class AssignmentLedger {
 public:
  AssignmentLedger(const protocol::RunSpec& spec, const ProbabilityTable& layout)
      : spec_(&spec), layout_(&layout) {}
  // A new incarnation of walker `id` holds no assignment yet.
  void reset(const std::string& id);
  void delivered(const std::string& id, const wire::WalkerAssignment& assignment);
  std::string check_batch(const std::string& id, const wire::ReinforcementBatch& batch) const;

 private:
  struct Held {
    std::string id;
    std::uint64_t epoch = 0;
    bool any = false;
    std::vector<std::uint8_t> states;  // by state: in the assignment
  };
  Held& held(const std::string& id);
  const Held* find(const std::string& id) const;

  const protocol::RunSpec* spec_;
  const ProbabilityTable* layout_;
  std::vector<Held> walkers_;
};

class ReportLedger {
 public:
  explicit ReportLedger(std::uint64_t run_id) : run_id_(run_id) {}
  void received(const wire::EpisodeReport& report);
  // "" when episodes 0..episodes-1 each came with exactly one content.
  std::string check(int episodes) const;
  std::string conflict() const { return conflict_; }

 private:
  std::uint64_t run_id_;
  std::vector<std::vector<wire::EpisodeReport>> by_episode_;
  std::string conflict_;
};

std::string MetricsMismatch(const std::vector<EpisodeMetrics>& got, const std::vector<EpisodeMetrics>& want,
                            int num_agents);

}  // namespace lamas::sim
