// File: sim_roles.hpp
// The simulator's own participants, beside the four machines:
//   MonitorSink  what `lamas monitor` would see of the run: every EpisodeReport
//   RogueNode    a participant of another run (another run id and game hash)
//                that now and then sends batches, ticks and shards into the
//                domain; design section 4 says they are only ever rejected.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "common/automata/probability_table.hpp"
#include "common/protocol/role.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/sim/sim_rng.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim {

class MonitorSink : public protocol::Role {
 public:
  using OnReport = std::function<void(const wire::EpisodeReport&)>;
  explicit MonitorSink(OnReport on_report) : on_report_(std::move(on_report)) {}

  void start(Time, protocol::Outbox&) override {}
  void on_input(Time, const protocol::Input& input, protocol::Outbox&) override;
  void on_timer(Time, protocol::Outbox&) override {}
  Time next_timer() const override { return kNever; }
  bool finished() const override { return false; }

 private:
  OnReport on_report_;
};

class RogueNode : public protocol::Role {
 public:
  // `run`: the honest run; the rogue's samples carry another run id and game
  // hash but the same table layout and plausible values. Sends one sample
  // every `period` on average while `active()`.
  RogueNode(const protocol::RunSpec& run, const ProbabilityTable& table, SimRng rng, Time period,
            std::function<bool()> active);

  void start(Time now, protocol::Outbox& out) override;
  void on_input(Time, const protocol::Input&, protocol::Outbox&) override {}
  void on_timer(Time now, protocol::Outbox& out) override;
  Time next_timer() const override { return next_; }
  bool finished() const override { return false; }
  std::uint64_t sent() const { return sent_; }

 private:
  protocol::Payload sample();

  protocol::RunSpec other_;
  const ProbabilityTable* table_;
  SimRng rng_;
  Time period_;
  std::function<bool()> active_;
  Time next_ = kNever;
  std::uint64_t sent_ = 0;
};

}  // namespace lamas::sim
