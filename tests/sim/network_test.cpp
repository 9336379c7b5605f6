// The simulated network keeps the promises of the topics' QoS (topic_qos.hpp)
// under faults: durable history for late joiners, keep-last overwrite of a
// lost sample, write order on reliable streams, loss and reordering on
// best-effort ones, partitions that heal, liveliness and matching.
#include "common/sim/network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "common/sim/cluster.hpp"
#include "tests/sim/test_roles.hpp"

namespace lamas::sim {
namespace {

using protocol::Payload;
using testing::Probe;
using testing::ProbeLog;

class NullHooks : public ClusterHooks {};

// A cluster of probes, each on its own host.
class ProbeCluster {
 public:
  explicit ProbeCluster(LinkModel model, std::uint64_t seed = 1)
      : trace_(64, false), cluster_(seed, model, hooks_, trace_) {}

  int add(TopicMask reads, TopicMask writes, std::vector<std::pair<Time, Payload>> script = {}, int host = -1) {
    auto log = std::make_shared<ProbeLog>();
    logs_.push_back(log);
    NodeSpec spec;
    spec.name = "probe-" + std::to_string(logs_.size() - 1);
    spec.host = host >= 0 ? host : cluster_.add_host();
    spec.reads = reads;
    spec.writes = writes;
    spec.make = [log, script](std::uint32_t) { return std::make_unique<Probe>(log, script); };
    return cluster_.add_node(std::move(spec));
  }
  ProbeLog& log(int node) { return *logs_[node]; }
  Cluster& cluster() { return cluster_; }

 private:
  NullHooks hooks_;
  Trace trace_;
  Cluster cluster_;
  std::vector<std::shared_ptr<ProbeLog>> logs_;
};

template <class T, class Get>
std::vector<std::uint64_t> Field(const ProbeLog& log, Get get) {
  std::vector<std::uint64_t> out;
  for (const testing::Received& r : log.samples) {
    if (const T* m = std::get_if<T>(&r.payload)) out.push_back(get(*m));
  }
  return out;
}

TEST(SimNetwork, LateJoinerGetsTheDurableHistoryAndNothingVolatile) {
  ProbeCluster net(LinkModel{});
  const int writer = net.add(0, MaskOf({Topic::kShard, Topic::kTick}),
                             {{Ms(0), testing::ShardAt(0, 1)},
                              {Ms(1), testing::ShardAt(0, 2)},
                              {Ms(2), testing::ShardAt(1, 1)},
                              {Ms(3), testing::TickAt(5)}});
  const int late = net.add(MaskOf({Topic::kShard, Topic::kTick}), 0);
  net.cluster().boot(writer, Ms(0));
  net.cluster().boot(late, Ms(500));
  net.cluster().run(Sec(5));
  // Keep-last 1 per shard: the newest version of each; the volatile tick is gone.
  EXPECT_EQ(Field<wire::AutomatonShard>(net.log(late), [](const wire::AutomatonShard& m) -> std::uint64_t { return m.version(); }), (std::vector<std::uint64_t>{2, 1}));
  EXPECT_EQ(Field<wire::AutomatonShard>(net.log(late), [](const wire::AutomatonShard& m) -> std::uint64_t { return m.shard(); }), (std::vector<std::uint64_t>{0, 1}));
  EXPECT_TRUE(Field<wire::Tick>(net.log(late), [](const wire::Tick& m) -> std::uint64_t { return m.step(); }).empty());
}

TEST(SimNetwork, CrashedWritersHistoryIsNotReplayed) {
  ProbeCluster net(LinkModel{});
  const int writer = net.add(0, MaskOf({Topic::kShard}), {{Ms(0), testing::ShardAt(0, 1)}});
  const int late = net.add(MaskOf({Topic::kShard}), 0);
  net.cluster().boot(writer, Ms(0));
  net.cluster().at(Ms(100), [&] { net.cluster().crash(writer); });
  net.cluster().boot(late, Ms(500));
  net.cluster().run(Sec(5));
  EXPECT_TRUE(net.log(late).samples.empty());
}

TEST(SimNetwork, KeepLastHistoryOverwritesALostSampleBeforeItIsRepaired) {
  LinkModel lossy;
  lossy.loss = 1.0;  // every sample is lost once
  ProbeCluster net(lossy);
  // Two versions of one shard 1 ms apart: the first is overwritten before its repair.
  const int writer = net.add(0, MaskOf({Topic::kShard}), {{Ms(100), testing::ShardAt(0, 1)}, {Ms(101), testing::ShardAt(0, 2)}});
  const int reader = net.add(MaskOf({Topic::kShard}), 0);
  net.cluster().boot(writer, Ms(0));
  net.cluster().boot(reader, Ms(0));
  net.cluster().run(Sec(5));
  EXPECT_EQ(Field<wire::AutomatonShard>(net.log(reader), [](const wire::AutomatonShard& m) -> std::uint64_t { return m.version(); }), (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(net.cluster().counts().dropped, 1u);
  EXPECT_EQ(net.cluster().counts().retransmitted, 2u);
}

TEST(SimNetwork, KeepAllRepairsEveryLostSample) {
  LinkModel lossy;
  lossy.loss = 1.0;
  ProbeCluster net(lossy);
  std::vector<std::pair<Time, Payload>> script;
  for (int i = 0; i < 50; ++i) script.push_back({Ms(100) + Us(10 * i), testing::Batch("walker-1", i)});
  const int writer = net.add(0, MaskOf({Topic::kReinforcement}), script);
  const int store = net.add(MaskOf({Topic::kReinforcement}), 0);
  net.cluster().boot(writer, Ms(0));
  net.cluster().boot(store, Ms(0));
  net.cluster().run(Sec(5));
  const auto got = Field<wire::ReinforcementBatch>(net.log(store), [](const wire::ReinforcementBatch& m) -> std::uint64_t { return m.batch(); });
  ASSERT_EQ(got.size(), 50u);
  EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
  EXPECT_EQ(net.cluster().counts().dropped, 0u);
}

TEST(SimNetwork, ReliableStreamIsDeliveredInWriteOrderUnderJitterLossAndDuplication) {
  LinkModel rough;
  rough.jitter = Ms(5);  // far more than the 100 us between writes
  rough.loss = 0.1;
  rough.duplicate = 0.1;
  rough.spike = 0.05;
  ProbeCluster net(rough, /*seed=*/42);
  std::vector<std::pair<Time, Payload>> script;
  for (int i = 0; i < 2000; ++i) script.push_back({Ms(100) + Us(100 * i), testing::TickAt(i)});
  const int referee = net.add(0, MaskOf({Topic::kTick}), script);
  const int agent = net.add(MaskOf({Topic::kTick}), 0);
  net.cluster().boot(referee, Ms(0));
  net.cluster().boot(agent, Ms(0));
  net.cluster().run(Sec(10));
  const auto steps = Field<wire::Tick>(net.log(agent), [](const wire::Tick& m) -> std::uint64_t { return m.step(); });
  EXPECT_TRUE(std::is_sorted(steps.begin(), steps.end()));  // duplicates come right behind
  std::vector<std::uint64_t> distinct = steps;
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  EXPECT_EQ(distinct.size(), 2000u);  // keep-last 1024 never overwrites a 25 ms repair
  EXPECT_GT(net.cluster().counts().duplicated, 150u);
  EXPECT_GT(net.cluster().counts().retransmitted, 150u);
}

TEST(SimNetwork, BestEffortLosesAboutTheLossRateAndReorders) {
  LinkModel rough;
  rough.loss = 0.2;
  rough.reorder = 0.2;
  ProbeCluster net(rough, /*seed=*/7);
  std::vector<std::pair<Time, Payload>> script;
  for (int i = 0; i < 10000; ++i) script.push_back({Ms(100) + Us(200 * i), testing::Beat("walker-1", i)});
  const int walker = net.add(0, MaskOf({Topic::kHeartbeat}), script);
  const int store = net.add(MaskOf({Topic::kHeartbeat}), 0);
  net.cluster().boot(walker, Ms(0));
  net.cluster().boot(store, Ms(0));
  net.cluster().run(Sec(10));
  const auto beats = Field<wire::WalkerHeartbeat>(net.log(store), [](const wire::WalkerHeartbeat& m) -> std::uint64_t { return m.beat(); });
  // 10,000 draws at p = 0.2: the delivered share is 0.8 +- 0.01 (more than 2.5 sigma).
  EXPECT_NEAR(static_cast<double>(beats.size()) / 10000.0, 0.8, 0.01);
  EXPECT_FALSE(std::is_sorted(beats.begin(), beats.end()));
  EXPECT_GT(net.cluster().counts().reordered, 100u);
}

TEST(SimNetwork, PartitionHoldsReliableSamplesUntilItHealsAndLosesBestEffortOnes) {
  ProbeCluster net(LinkModel{});
  const int writer = net.add(0, MaskOf({Topic::kTick, Topic::kHeartbeat}),
                             {{Ms(200), testing::TickAt(1)}, {Ms(210), testing::Beat("walker-1", 1)},
                              {Ms(220), testing::TickAt(2)}});
  const int reader = net.add(MaskOf({Topic::kTick, Topic::kHeartbeat}), 0);
  net.cluster().boot(writer, Ms(0));
  net.cluster().boot(reader, Ms(0));
  net.cluster().at(Ms(150), [&] {
    net.cluster().network().partition(net.cluster().network().host_of(writer),
                                      net.cluster().network().host_of(reader), Ms(150), Ms(800));
  });
  net.cluster().run(Sec(5));
  const ProbeLog& log = net.log(reader);
  ASSERT_EQ(Field<wire::Tick>(log, [](const wire::Tick& m) -> std::uint64_t { return m.step(); }), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_TRUE(Field<wire::WalkerHeartbeat>(log, [](const wire::WalkerHeartbeat& m) -> std::uint64_t { return m.beat(); }).empty());
  for (const testing::Received& r : log.samples) EXPECT_GE(r.at, Ms(800));
  EXPECT_TRUE(log.gone.empty());  // shorter than the 1 s liveliness lease
}

TEST(SimNetwork, PartitionLongerThanTheLeaseMakesTheWalkerGoneAndHealingBringsItBack) {
  std::vector<std::pair<Time, Payload>> beats;
  for (int i = 0; i < 30; ++i) beats.push_back({Ms(100) + Ms(200) * i, testing::Beat("walker-1", i)});
  ProbeCluster net(LinkModel{});
  const int walker = net.add(0, MaskOf({Topic::kHeartbeat}), beats);
  const int store = net.add(MaskOf({Topic::kHeartbeat}), 0);
  net.cluster().boot(walker, Ms(0));
  net.cluster().boot(store, Ms(0));
  net.cluster().at(Ms(1000), [&] {
    net.cluster().network().partition(net.cluster().network().host_of(walker),
                                      net.cluster().network().host_of(store), Ms(1000), Ms(3500));
  });
  net.cluster().run(Sec(10));
  const ProbeLog& log = net.log(store);
  ASSERT_EQ(log.gone.size(), 1u);
  EXPECT_EQ(log.gone[0].key, "walker-1");
  const auto got = Field<wire::WalkerHeartbeat>(log, [](const wire::WalkerHeartbeat& m) -> std::uint64_t { return m.beat(); });
  EXPECT_EQ(got.back(), 29u);  // heartbeats flow again after the heal
}

TEST(SimNetwork, CrashedWalkersHeartbeatInstanceGoesAfterTheLeaseUnlessItsRestartTookItOver) {
  std::vector<std::pair<Time, Payload>> beats;
  for (int i = 0; i < 10; ++i) beats.push_back({Ms(100) * i, testing::Beat("walker-1", i)});
  ProbeCluster net(LinkModel{});
  const int walker = net.add(0, MaskOf({Topic::kHeartbeat}), beats);
  const int store = net.add(MaskOf({Topic::kHeartbeat}), 0);
  net.cluster().boot(walker, Ms(0));
  net.cluster().boot(store, Ms(0));
  net.cluster().at(Ms(500), [&] { net.cluster().crash(walker); });
  net.cluster().run(Sec(3));
  ASSERT_EQ(net.log(store).gone.size(), 1u);
  EXPECT_EQ(net.log(store).gone[0].key, "walker-1");

  ProbeCluster again(LinkModel{});
  const int w2 = again.add(0, MaskOf({Topic::kHeartbeat}), beats);
  const int s2 = again.add(MaskOf({Topic::kHeartbeat}), 0);
  again.cluster().boot(w2, Ms(0));
  again.cluster().boot(s2, Ms(0));
  again.cluster().at(Ms(500), [&] {
    again.cluster().crash(w2);
    again.cluster().boot(w2, Ms(700));
  });
  again.cluster().run(Sec(3));
  EXPECT_TRUE(again.log(s2).gone.empty());
}

TEST(SimNetwork, ReaderIsToldHowManyActionWritersItMatches) {
  ProbeCluster net(LinkModel{});
  const int referee = net.add(MaskOf({Topic::kAction}), 0);
  const int a0 = net.add(0, MaskOf({Topic::kAction}));
  const int a1 = net.add(0, MaskOf({Topic::kAction}));
  net.cluster().boot(referee, Ms(0));
  net.cluster().boot(a0, Ms(10));
  net.cluster().boot(a1, Ms(100));
  net.cluster().at(Sec(1), [&] { net.cluster().crash(a0); });
  net.cluster().run(Sec(5));
  std::vector<int> counts;
  for (const auto& m : net.log(referee).matched) counts.push_back(m.writers);
  EXPECT_EQ(counts, (std::vector<int>{1, 2, 1}));
}

TEST(SimNetwork, SameSeedSameDeliveriesOtherSeedOthers) {
  const auto run = [](std::uint64_t seed) {
    LinkModel rough;
    rough.jitter = Ms(2);
    rough.loss = 0.1;
    rough.duplicate = 0.1;
    rough.reorder = 0.3;
    ProbeCluster net(rough, seed);
    std::vector<std::pair<Time, Payload>> script;
    for (int i = 0; i < 300; ++i) script.push_back({Ms(50) + Us(300 * i), testing::Beat("w", i)});
    const int w = net.add(0, MaskOf({Topic::kHeartbeat}), script);
    const int s = net.add(MaskOf({Topic::kHeartbeat}), 0);
    net.cluster().boot(w, Ms(0));
    net.cluster().boot(s, Ms(0));
    net.cluster().run(Sec(5));
    std::vector<std::pair<std::int64_t, std::uint64_t>> got;
    for (const auto& r : net.log(s).samples) got.push_back({r.at.count(), std::get<wire::WalkerHeartbeat>(r.payload).beat()});
    return got;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(SimClock, TrueTimeOfIsTheFirstTrueTimeTheLocalClockReaches) {
  for (double drift : {-150.0, 0.0, 37.5, 200.0}) {
    const NodeClock clock{.offset = Ms(-1234), .drift_ppm = drift};
    for (std::int64_t local_ms : {0, 5, 999, 123456}) {
      const Time local = Ms(local_ms) + Us(3);
      const Time t = clock.true_time_of(local);
      EXPECT_GE(clock.local(t), local);
      EXPECT_LT(clock.local(t - Time(1)), local);
    }
  }
}

}  // namespace
}  // namespace lamas::sim
