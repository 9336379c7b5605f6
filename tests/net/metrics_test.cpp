// The services' Prometheus metrics (issue 11 item 6): `lamas launch
// --metrics-port P` gives the store P, the referee P+1, then the agents and
// walkers; a lockstep launch is scraped with curl while it runs and its
// counters increase; a port in use is refused before any process starts.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <sstream>
#include <thread>

#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include "common/net/metrics_endpoint.hpp"
#include "common/net/role_metrics.hpp"
#include "common/protocol/store_core.hpp"
#include "tests/net/net_support.hpp"

namespace lamas::net::testing {
namespace {

using lamas::testing::RunCommand;
using lamas::testing::TempDir;
using Clock = std::chrono::steady_clock;

// A first port with `count` free ports after it, apart for each test process's domain.
int FreePorts(int count) {
  for (int base = 20000 + Domain() * 40; base < 60000; base += 233 * 40) {
    bool free = true;
    for (int p = base; p < base + count && free; ++p) free = PortFree("127.0.0.1", p);
    if (free) return base;
  }
  ADD_FAILURE() << "no free ports";
  return 0;
}

std::string Scrape(int port) {
  return RunCommand("curl -s --max-time 2 http://127.0.0.1:" + std::to_string(port) + "/metrics").out;
}

// The value of `series` (a name with its labels, as exposed), or -1 when absent.
double Value(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  }
  return -1;
}

// Polls `port` until `ok` holds for its metrics (true) or `timeout` passes.
bool ScrapeUntil(int port, const std::function<bool(const std::string&)>& ok, std::chrono::seconds timeout,
                 std::string* last = nullptr) {
  const auto deadline = Clock::now() + timeout;
  std::string text;
  do {
    text = Scrape(port);
    if (ok(text)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a poll interval, not a synchronisation
  } while (Clock::now() < deadline);
  if (last != nullptr) *last = text;
  return ok(text);
}

// Holds a listening TCP socket on 127.0.0.1:port.
class BusyPort {
 public:
  explicit BusyPort(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    EXPECT_GE(fd_, 0);
    sockaddr_in where{};
    where.sin_family = AF_INET;
    where.sin_port = htons(static_cast<std::uint16_t>(port));
    where.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const int on = 1;  // over the TIME_WAIT connections an earlier scrape of this port left
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&where), sizeof where), 0);
    EXPECT_EQ(::listen(fd_, 1), 0);
  }
  ~BusyPort() { ::close(fd_); }

 private:
  int fd_;
};

std::string LaunchCommand(int port) {
  return Bin("lamas") + " launch --quiet --domain " + std::to_string(Domain()) + " --walkers 2 --metrics-port " +
         std::to_string(port) + " " + QuickRunFlags(20, 1);
}

// The store's metrics derive from CounterFields(): every rejection counter is
// one series of lamas_store_updates_rejected_total, with the StoreStats value.
TEST(Metrics, EveryRejectionCounterOfTheStoreIsOneSeriesWithItsStoreStatsValue) {
  prometheus::Registry registry;
  const protocol::StoreMachine store(protocol::StoreConfig{});
  StoreMetrics metrics(registry, store);
  protocol::StoreCounters counters;
  std::uint64_t value = 1;
  for (const protocol::CounterField& field : protocol::CounterFields()) counters.*field.member = value++;
  protocol::RunSpec spec;
  metrics.observe(protocol::Payload(protocol::ToStoreStats(spec, 0, counters, 42, 0.0)));
  const std::string text = prometheus::TextSerializer().Serialize(registry.Collect());
  value = 1;
  int rejections = 0;
  for (const protocol::CounterField& field : protocol::CounterFields()) {
    const double expected = static_cast<double>(value++);
    if (!field.rejection) continue;
    ++rejections;
    EXPECT_EQ(Value(text, std::string("lamas_store_updates_rejected_total{reason=\"") + field.name + "\"}"), expected)
        << field.name << "\n" << text;
  }
  EXPECT_GT(rejections, 0);
  EXPECT_EQ(Value(text, "lamas_store_updates_applied_total"), static_cast<double>(counters.applied)) << text;
  EXPECT_EQ(Value(text, "lamas_store_table_version"), 42) << text;
  EXPECT_EQ(Value(text, "lamas_walkers_live"), 0) << text;
}

TEST(Metrics, DryRunShowsTheStorePTheRefereePPlusOneThenAgentsAndWalkers) {
  const auto r = RunCommand(LaunchCommand(9100) + " --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  const std::vector<std::string> programs = {"lamas-store", "lamas-referee", "lamas-agent",
                                             "lamas-agent", "lamas-walker", "lamas-walker"};
  int port = 9100;
  for (const std::string& program : programs) {
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind(program + " ", 0), 0u) << line;
    EXPECT_NE(line.find(" --metrics-port " + std::to_string(port++)), std::string::npos) << line;
    EXPECT_EQ(line.find("--metrics-address"), std::string::npos) << line;
  }
  const auto a = RunCommand(LaunchCommand(9100) + " --dry-run --metrics-address 0.0.0.0");
  EXPECT_NE(a.out.find("--metrics-port 9100 --metrics-address 0.0.0.0"), std::string::npos) << a.out;
}

TEST(Metrics, APortInUseIsOneLineAndExitCode2BeforeAnyProcessStarts) {
  const int port = FreePorts(6);
  BusyPort busy(port + 1);
  TempDir dir;
  const auto r = RunCommand(LaunchCommand(port) + " --out " + dir.path() + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "lamas: --metrics-port " + std::to_string(port) + ": port " + std::to_string(port + 1) +
                       " (the referee's) is in use on 127.0.0.1\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out/logs"));
}

TEST(Metrics, AServiceRefusesAMetricsPortInUseWithOneLine) {
  const int port = FreePorts(1);
  BusyPort busy(port);
  const auto r = RunCommand("timeout 10 " + Bin("lamas-walker") + " --domain " + std::to_string(Domain()) + " --metrics-port " +
                            std::to_string(port));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "lamas-walker: --metrics-port " + std::to_string(port) + ": cannot listen on 127.0.0.1:" +
                       std::to_string(port) + " (in use, or not an address of this host)\n");
}

TEST(Metrics, ALockstepLaunchIsScrapedWhileItRunsAndItsCountersIncrease) {
  const int port = FreePorts(6);
  const int store = port, referee = port + 1, agent = port + 2, walker = port + 4;
  TempDir dir;
  ProcessGroup group;  // its destructor stops the launch (which stops its children) if a check fails
  group.start("launch", Bin("lamas"),
              {"launch", "--quiet", "--domain", std::to_string(Domain()), "--walkers", "2", "--metrics-port",
               std::to_string(port), "--game", "gg1", "--algorithm", "proposed", "--episodes", "100000", "--seed",
               "1", "--out", dir.path() + "/out"},
              dir.path() + "/launch.log");
  std::string text;
  const auto applied = [](const std::string& t) { return Value(t, "lamas_store_updates_applied_total"); };
  const auto steps = [](const std::string& t) { return Value(t, "lamas_referee_steps_total"); };
  ASSERT_TRUE(ScrapeUntil(store, [&](const std::string& t) { return applied(t) > 0; }, std::chrono::seconds(60), &text))
      << text;
  const double applied0 = applied(text);
  EXPECT_GT(Value(text, "lamas_store_table_version"), 0) << text;
  for (const char* reason : {"unknown_automaton", "action_out_of_range", "non_finite_beta", "beta_out_of_range",
                             "wrong_run", "wrong_game", "malformed_batch", "empty_batch", "oversized_batch"}) {
    EXPECT_EQ(Value(text, std::string("lamas_store_updates_rejected_total{reason=\"") + reason + "\"}"), 0) << reason;
  }
  EXPECT_TRUE(ScrapeUntil(store, [&](const std::string& t) { return applied(t) > applied0; }, std::chrono::seconds(30)));
  EXPECT_TRUE(ScrapeUntil(store, [](const std::string& t) { return Value(t, "lamas_walkers_live") == 2; },
                          std::chrono::seconds(30), &text)) << text;
  EXPECT_TRUE(ScrapeUntil(store, [](const std::string& t) { return Value(t, "lamas_checkpoint_write_seconds_count") > 0; },
                          std::chrono::seconds(30), &text)) << text;

  ASSERT_TRUE(ScrapeUntil(referee, [&](const std::string& t) { return steps(t) > 0; }, std::chrono::seconds(30), &text))
      << text;
  const double steps0 = steps(text);
  const double episodes0 = Value(text, "lamas_referee_episodes_total");
  EXPECT_GE(episodes0, 0) << text;
  EXPECT_TRUE(ScrapeUntil(referee, [&](const std::string& t) { return steps(t) > steps0; }, std::chrono::seconds(30)));
  EXPECT_TRUE(ScrapeUntil(referee, [&](const std::string& t) {
    return Value(t, "lamas_referee_episodes_total") > episodes0; }, std::chrono::seconds(60), &text)) << text;

  const auto trips = [](const std::string& t) { return Value(t, "lamas_agent_round_trip_seconds_count"); };
  ASSERT_TRUE(ScrapeUntil(agent, [&](const std::string& t) { return trips(t) > 0; }, std::chrono::seconds(30), &text))
      << text;
  const double trips0 = trips(text);
  EXPECT_TRUE(ScrapeUntil(agent, [&](const std::string& t) { return trips(t) > trips0; }, std::chrono::seconds(30)));
  EXPECT_GT(Value(text, "lamas_agent_round_trip_seconds_bucket{le=\"+Inf\"}"), 0) << text;
  EXPECT_TRUE(ScrapeUntil(walker, [](const std::string& t) {
    return Value(t, "lamas_walker_reinforcements_sent_total") > 0; }, std::chrono::seconds(30), &text)) << text;

  group.signal("launch", SIGTERM);
  EXPECT_TRUE(group.wait_for("launch", std::chrono::seconds(20))) << "the launch did not stop";
  EXPECT_EQ(Scrape(store), "") << "the store still serves after the launch ended";
}

}  // namespace
}  // namespace lamas::net::testing
