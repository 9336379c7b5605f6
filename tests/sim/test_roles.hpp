// File: test_roles.hpp
// Small roles for testing the simulator's machinery (network, cluster) without
// the protocol's machines: a Probe publishes what its script says at the
// local times it says, and records every input it gets.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "common/protocol/role.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim::testing {

struct Received {
  Time at;  // the probe's local time
  protocol::Payload payload;
  protocol::WriterId writer;
};

struct ProbeLog {
  std::vector<Received> samples;
  std::vector<protocol::InstanceGone> gone;
  std::vector<protocol::WritersMatched> matched;
};

class Probe : public protocol::Role {
 public:
  // `script`: (local time since start, payload) in time order.
  Probe(std::shared_ptr<ProbeLog> log, std::vector<std::pair<Time, protocol::Payload>> script)
      : log_(std::move(log)), script_(script.begin(), script.end()) {}

  void start(Time now, protocol::Outbox& out) override {
    started_ = now;
    on_timer(now, out);
  }
  void on_input(Time now, const protocol::Input& input, protocol::Outbox&) override {
    if (const auto* d = std::get_if<protocol::Delivery>(&input)) {
      log_->samples.push_back({now, *d->payload, d->writer});
    } else if (const auto* g = std::get_if<protocol::InstanceGone>(&input)) {
      log_->gone.push_back(*g);
    } else {
      log_->matched.push_back(std::get<protocol::WritersMatched>(input));
    }
  }
  void on_timer(Time now, protocol::Outbox& out) override {
    while (!script_.empty() && started_ + script_.front().first <= now) {
      out.publish(script_.front().second);
      script_.pop_front();
    }
  }
  Time next_timer() const override { return script_.empty() ? kNever : started_ + script_.front().first; }
  bool finished() const override { return false; }

 private:
  std::shared_ptr<ProbeLog> log_;
  std::deque<std::pair<Time, protocol::Payload>> script_;
  Time started_{0};
};

inline protocol::Payload TickAt(std::uint64_t step) {
  wire::Tick tick;
  tick.run_id(7);
  tick.step(step);
  return tick;
}

inline protocol::Payload ShardAt(std::uint32_t shard, std::uint64_t version) {
  wire::AutomatonShard s;
  s.run_id(7);
  s.shard(shard);
  s.version(version);
  return s;
}

inline protocol::Payload Beat(const std::string& walker, std::uint64_t beat) {
  wire::WalkerHeartbeat h;
  h.walker(walker);
  h.run_id(7);
  h.beat(beat);
  return h;
}

inline protocol::Payload Batch(const std::string& source, std::uint64_t batch) {
  wire::ReinforcementBatch b;
  b.source(source);
  b.run_id(7);
  b.batch(batch);
  return b;
}

}  // namespace lamas::sim::testing
