// Lockstep parity (design S5, S7): `lamas launch --mode lockstep` runs every
// role as its own process on loopback and must end with the very table that
// `lamas train --runs 1` computes in process, whatever the walker count.
#include <gtest/gtest.h>

#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;

void ExpectLaunchMatchesTrain(int walkers, int episodes, int seed) {
  const std::string flags = QuickRunFlags(episodes, seed);
  const std::string train = TrainSummary(flags);
  const auto launch = Launch(flags + " --mode lockstep --walkers " + std::to_string(walkers));
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  ASSERT_FALSE(JsonField(train, "table_sha256").empty());
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train, "table_sha256"));
  EXPECT_EQ(JsonField(launch.out, "nash_path_rate"), JsonField(train, "nash_path_rate"));
  EXPECT_EQ(JsonField(launch.out, "la_updates"), JsonField(train, "la_updates"));
  // Step 0 starts with whichever walkers are there after the start grace;
  // any that are not yet are computed by the store, so only the table is exact.
  EXPECT_LE(std::stoi(JsonField(launch.out, "walkers_max")), walkers);
  EXPECT_EQ(JsonField(launch.out, "entropy_only_steps"), "0");
  EXPECT_EQ(JsonField(launch.out, "store_rejected"), "0");
}

// One and four walkers, walkers joining, leaving and crashing: tests/sim
// (Simulation.*, Scenario.*) on simulated time; here the real executables.
TEST(LockstepParity, TwoWalkerProcessesGiveTheInProcessTable) { ExpectLaunchMatchesTrain(2, 20, 12); }

// deploy/profiles/lossy-10.xml: every process drops 10% of the DATA,
// HEARTBEAT and ACKNACK messages it sends (Fast DDS's test transport);
// reliable topics repair it, so lockstep still gives the in-process table.
// Six roles on one host: the fifth and sixth participant meet only through
// the initial peers lossy_transport.cpp writes out (tests/dds, LossyProfile).
TEST(LockstepParity, TwoWalkerProcessesUnderTenPercentLossGiveTheInProcessTable) {
  const std::string flags = QuickRunFlags(20, 15);
  const std::string train = TrainSummary(flags);
  const auto launch = Launch(flags + " --mode lockstep --walkers 2 --dds-profile " + std::string(LAMAS_SOURCE_DIR) +
                             "/deploy/profiles/lossy-10.xml");
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  ASSERT_FALSE(JsonField(train, "table_sha256").empty());
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train, "table_sha256"));
  EXPECT_EQ(JsonField(launch.out, "store_rejected"), "0");
  EXPECT_EQ(JsonField(launch.out, "walkers_distinct"), "2");  // both walkers found the store
}

// No walker at all: the store computes every dummy group itself (S7: who
// computes a group never changes what it computes), so the run is the
// in-process proposed one, stigmergy included (issue 10, item 4).
TEST(LockstepParity, ZeroWalkersGiveTheInProcessProposedTable) {
  const std::string flags = QuickRunFlags(15, 14);
  const auto launch = Launch(flags + " --mode lockstep --walkers 0");
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  EXPECT_NE(JsonField(launch.out, "steps"), "0");
  EXPECT_EQ(JsonField(launch.out, "entropy_only_steps"), "0");
  EXPECT_EQ(JsonField(launch.out, "walkers_distinct"), "0");
  EXPECT_NE(JsonField(launch.out, "store_own_dummy_updates"), "0");
  const std::string train = TrainSummary(flags);
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train, "table_sha256"));
  EXPECT_EQ(JsonField(launch.out, "la_updates"), JsonField(train, "la_updates"));
}

// The table split by state over store processes (issue 14): each serves its
// partition's automata, walkers send each update to its owner, and the run
// is still the in-process one, with walkers and without (the partitions then
// compute the dummy groups themselves from each other's shards).
void ExpectPartitionedLaunchMatchesTrain(int stores, int walkers, int episodes, int seed) {
  const std::string flags = QuickRunFlags(episodes, seed);
  const std::string train = TrainSummary(flags);
  const auto launch = Launch(flags + " --mode lockstep --stores " + std::to_string(stores) + " --walkers " +
                             std::to_string(walkers));
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  ASSERT_FALSE(JsonField(train, "table_sha256").empty());
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train, "table_sha256"));
  EXPECT_EQ(JsonField(launch.out, "la_updates"), JsonField(train, "la_updates"));
  EXPECT_EQ(JsonField(launch.out, "store_partitions"), std::to_string(stores));
  EXPECT_EQ(JsonField(launch.out, "store_rejected"), "0");
  EXPECT_EQ(JsonField(launch.out, "entropy_only_steps"), "0");
  for (int p = 0; p < stores; ++p) {
    EXPECT_NE(launch.out.find("\"store-" + std::to_string(p) + "\""), std::string::npos) << launch.out;
  }
}

TEST(LockstepParity, TwoStorePartitionsAndThreeWalkerProcessesGiveTheInProcessTable) {
  ExpectPartitionedLaunchMatchesTrain(2, 3, 20, 16);
}

TEST(LockstepParity, ThreeStorePartitionsWithoutWalkersGiveTheInProcessTable) {
  ExpectPartitionedLaunchMatchesTrain(3, 0, 15, 17);
}

}  // namespace
}  // namespace lamas::net::testing
