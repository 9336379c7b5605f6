// File: spec_gate.hpp
// What the store, the agents and the walkers do before anything else: wait
// for the run's GameSpec (design section 2: they need nothing but the domain).
// The first GameSpec of the configured run (run_id 0: of any run) is checked
// and turned into the RunSpec (FromGameSpec: a wrong protocol version or game
// hash throws UsageError, a refusal); later ones are ignored.
//
//   SpecGate gate(config.run_id, config.expect_game_hash);
//   if (gate.admit(input)) begin(*gate.spec());
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/protocol/role.hpp"
#include "common/protocol/run_spec.hpp"

namespace lamas::protocol {

class SpecGate {
 public:
  SpecGate(std::uint64_t run_id, std::string expect_game_hash)
      : run_id_(run_id), expect_(std::move(expect_game_hash)) {}

  // True when `input` is the awaited GameSpec (spec() is then set).
  // Samples delivered before it are kept (the newest kMaxEarly): a durable
  // shard or assignment of another writer can arrive before the GameSpec,
  // and the store publishes neither again until something changes
  // (docs FOUND.md, simulator seed 1: a lockstep run stalls at step 0).
  bool admit(const Input& input) {
    if (spec_) return false;
    const auto* delivery = std::get_if<Delivery>(&input);
    if (delivery == nullptr) return false;
    const auto* sample = std::get_if<wire::GameSpec>(delivery->payload);
    if (sample == nullptr || (run_id_ != 0 && sample->run_id() != run_id_)) {
      if (sample == nullptr) keep(*delivery);
      return false;
    }
    spec_.emplace(FromGameSpec(*sample, expect_));
    return true;
  }
  const RunSpec* spec() const { return spec_ ? &*spec_ : nullptr; }
  // The samples that came before the GameSpec, in arrival order, once.
  std::vector<std::pair<Payload, WriterId>> take_early() { return std::exchange(early_, {}); }

 private:
  static constexpr std::size_t kMaxEarly = 4096;
  void keep(const Delivery& delivery) {
    if (early_.size() == kMaxEarly) early_.erase(early_.begin());
    early_.emplace_back(*delivery.payload, delivery.writer);
  }

  std::uint64_t run_id_;
  std::string expect_;
  std::optional<RunSpec> spec_;
  std::vector<std::pair<Payload, WriterId>> early_;
};

// The payload of `input` when it is a delivered sample of type T, else null.
template <class T>
const T* SampleOf(const Input& input) {
  const auto* delivery = std::get_if<Delivery>(&input);
  return delivery == nullptr ? nullptr : std::get_if<T>(delivery->payload);
}

// A steady_clock time point for helpers written against it (no clock is read).
inline std::chrono::steady_clock::time_point AsTimePoint(Time t) {
  return std::chrono::steady_clock::time_point(std::chrono::duration_cast<std::chrono::steady_clock::duration>(t));
}

// True when `report` is the run's last episode: every role ends on it.
bool IsFinalReport(const RunSpec& spec, const wire::EpisodeReport& report);

}  // namespace lamas::protocol
