// The simulated disk: a process crash keeps every write, a power loss only the synced ones.
#include "common/sim/sim_disk.hpp"

#include <gtest/gtest.h>

namespace lamas::sim {
namespace {

protocol::CheckpointWrite Write(std::uint64_t step, int records_before, int appended, bool sync) {
  protocol::CheckpointWrite w;
  for (int i = 0; i < appended; ++i) {
    proto::EpisodeRecord r;
    r.set_steps(static_cast<std::uint32_t>(records_before + i + 1));
    w.append.push_back(r);
  }
  w.checkpoint.set_step(step);
  w.checkpoint.set_episodes_in_log(static_cast<std::uint64_t>(records_before + appended));
  w.sync = sync;
  return w;
}

TEST(SimDisk, RestartReadsTheNewestCheckpointWithItsEpisodeRecords) {
  SimDisk disk;
  EXPECT_FALSE(disk.resumable());
  disk.execute(Write(10, 0, 2, true));
  disk.execute(Write(20, 2, 1, false));
  const auto r = disk.resumable();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->checkpoint.step(), 20u);
  ASSERT_EQ(r->checkpoint.episodes_size(), 3);
  EXPECT_EQ(r->checkpoint.episodes(2).steps(), 3u);
}

TEST(SimDisk, PowerLossGoesBackToTheLastSyncedCheckpointAndLog) {
  SimDisk disk;
  disk.execute(Write(10, 0, 2, true));
  disk.execute(Write(20, 2, 1, false));
  disk.power_loss();
  const auto r = disk.resumable();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->checkpoint.step(), 10u);
  EXPECT_EQ(r->checkpoint.episodes_size(), 2);
  EXPECT_EQ(disk.log_records(), 2u);
}

TEST(SimDisk, PowerLossBeforeAnySyncLeavesNothing) {
  SimDisk disk;
  disk.execute(Write(1, 0, 1, false));
  disk.power_loss();
  EXPECT_FALSE(disk.resumable());
}

TEST(SimDisk, OpeningTheLogForAResumedStoreDropsRecordsPastItsCheckpoint) {
  SimDisk disk;
  disk.execute(Write(10, 0, 3, true));
  disk.open_log(2);
  EXPECT_EQ(disk.log_records(), 2u);
  disk.open_log(0);  // a fresh run starts the log afresh
  EXPECT_EQ(disk.log_records(), 0u);
}

}  // namespace
}  // namespace lamas::sim
