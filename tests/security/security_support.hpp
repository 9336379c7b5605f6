// File: security_support.hpp
// What the secure-profile tests share: fresh keys per test process (the
// lamas CA and, for intruders, a second unrelated CA, both made by
// scripts/make_certs.sh into a temporary directory), and a trusted observer
// that watches a secure run with the roles that may: an agent's certificate
// for the GameSpec and the shards, a monitor's for StoreStats.
//
//   const Keys& keys = TestKeys();
//   SecureObserver observer(domain, keys.lamas);
//   protocol::RunSpec spec = observer.await_spec();
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/reader.hpp"
#include "common/net/net_node.hpp"
#include "common/protocol/table_replica.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas::net::testing {

struct Keys {
  std::string lamas;  // the run's keys
  std::string other;  // a complete key set of another CA
};
// Made once per process; removed at exit.
const Keys& TestKeys();

std::vector<std::string> SecurityArgs(const std::string& dir, const std::string& role = "");

class SecureObserver {
 public:
  SecureObserver(int domain, const std::string& keys);

  protocol::RunSpec await_spec(std::chrono::milliseconds timeout);
  // Takes what arrived; true once every shard of `spec` is held.
  bool poll_table();
  std::vector<double> table() const;  // the latest probabilities, automaton order
  // The store's latest StoreStats, waiting up to `timeout` for the first.
  std::optional<wire::StoreStats> stats(std::chrono::milliseconds timeout);

 private:
  NetNode agent_view_;
  NetNode monitor_view_;
  dds::Reader<wire::GameSpec> specs_;
  dds::Reader<wire::AutomatonShard> shards_;
  dds::Reader<wire::StoreStats> stats_;
  std::optional<protocol::RunSpec> spec_;
  std::optional<protocol::TableReplica> replica_;
  std::optional<wire::StoreStats> last_stats_;
};

}  // namespace lamas::net::testing
