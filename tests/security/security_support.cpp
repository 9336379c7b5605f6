#include "tests/security/security_support.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using Clock = std::chrono::steady_clock;

NodeOptions Secure(int domain, const std::string& keys, const std::string& role) {
  NodeOptions options;
  options.domain = domain;
  options.security = keys;
  options.security_role = role;
  return options;
}

void MakeKeys(const std::string& dir) {
  const auto r = lamas::testing::RunCommand(std::string(LAMAS_MAKE_CERTS) + " " + dir);
  if (r.exit_code != 0) throw std::runtime_error("make_certs.sh failed: " + r.err);
}

}  // namespace

const Keys& TestKeys() {
  static const auto dir = std::make_unique<lamas::testing::TempDir>();
  static const Keys keys = [] {
    Keys k{dir->path() + "/lamas", dir->path() + "/other"};
    MakeKeys(k.lamas);
    MakeKeys(k.other);
    return k;
  }();
  return keys;
}

std::vector<std::string> SecurityArgs(const std::string& dir, const std::string& role) {
  std::vector<std::string> args = {"--security", dir};
  if (!role.empty()) args.insert(args.end(), {"--security-role", role});
  return args;
}

SecureObserver::SecureObserver(int domain, const std::string& keys)
    : agent_view_(Secure(domain, keys, "agent")),
      monitor_view_(Secure(domain, keys, "monitor")),
      specs_(agent_view_.game_spec),
      shards_(agent_view_.shard),
      stats_(monitor_view_.store_stats) {}

RunSpec SecureObserver::await_spec(std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  while (!spec_ && Clock::now() < deadline) {
    for (const wire::GameSpec& s : specs_.take()) spec_ = FromGameSpec(s, "");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!spec_) throw std::runtime_error("no GameSpec from the secure referee");
  replica_.emplace(*spec_);
  return *spec_;
}

bool SecureObserver::poll_table() {
  for (const wire::AutomatonShard& shard : shards_.take()) replica_->apply(shard);
  return replica_->complete();
}

std::vector<double> SecureObserver::table() const {
  const auto values = replica_->table().values();
  return {values.begin(), values.end()};
}

std::optional<wire::StoreStats> SecureObserver::stats(std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  do {
    for (wire::StoreStats& s : stats_.take()) last_stats_ = std::move(s);
    if (last_stats_) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (Clock::now() < deadline);
  return last_stats_;
}

}  // namespace lamas::net::testing
