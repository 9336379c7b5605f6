// StoreCounters' table is their one declaration: every counter, each set to
// its own value, comes back unchanged through the checkpoint's proto and the
// StoreStats sample, and the rejections are exactly the table's.
#include <gtest/gtest.h>

#include "common/protocol/store_core.hpp"

namespace lamas::protocol {
namespace {

StoreCounters Distinct() {
  StoreCounters c;
  std::uint64_t value = 1;
  for (const CounterField& f : CounterFields()) c.*f.member = value++ * 1000003;
  return c;
}

void ExpectEqual(const StoreCounters& x, const StoreCounters& y) {
  for (const CounterField& f : CounterFields()) EXPECT_EQ(x.*f.member, y.*f.member) << f.name;
}

TEST(StoreCounterFields, EveryCounterRoundTripsThroughTheCheckpointProto) {
  const StoreCounters c = Distinct();
  proto::StoreCounters read;
  ASSERT_TRUE(read.ParseFromString(CountersToProto(c).SerializeAsString()));
  ExpectEqual(CountersFromProto(read), c);
  EXPECT_EQ(read.values_size(), static_cast<int>(CounterFields().size()));
}

TEST(StoreCounterFields, EveryCounterRoundTripsThroughStoreStats) {
  const StoreCounters c = Distinct();
  const wire::StoreStats stats = ToStoreStats(RunSpec{}, 0, c, /*version=*/4, /*updates_per_second=*/0);
  ExpectEqual(CountersFromStats(stats), c);
  EXPECT_EQ(stats.batches(), c.batches);
  EXPECT_EQ(stats.applied(), c.applied);
}

TEST(StoreCounterFields, RejectionsAreTheTablesRejectionCounters) {
  const StoreCounters c = Distinct();
  const wire::StoreStats stats = ToStoreStats(RunSpec{}, 0, c, 0, 0);
  std::uint64_t total = 0;
  std::size_t kinds = 0;
  for (const CounterField& f : CounterFields()) {
    if (!f.rejection) continue;
    total += c.*f.member;
    ++kinds;
  }
  EXPECT_EQ(c.rejected(), total);
  EXPECT_EQ(RejectedTotal(stats), total);
  EXPECT_EQ(RejectedByKind(stats).size(), kinds);
  EXPECT_EQ(kinds, 11u);  // duplicates and conflicts are not rejections
}

}  // namespace
}  // namespace lamas::protocol
