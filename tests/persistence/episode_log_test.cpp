// The episode log beside a checkpoint (common/persistence/episode_log.hpp):
// records come back in order, a damaged or missing record is refused with its
// number, a resumed writer keeps exactly the records its checkpoint counts,
// and a checkpoint counting more records than the log holds is refused in
// favour of the previous one.
#include "common/persistence/episode_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "common/persistence/atomic_file.hpp"
#include "common/persistence/checkpoint.hpp"
#include "tests/persistence/checkpoint_testing.hpp"

namespace lamas {
namespace {

using testing::ScratchDir;

proto::EpisodeRecord Record(int steps) {
  proto::EpisodeRecord r;
  r.set_steps(steps);
  r.add_reward(steps * 10.0);
  r.add_reward(-1.0);
  r.set_collisions(steps % 3);
  return r;
}

std::vector<int> Steps(const std::vector<proto::EpisodeRecord>& records) {
  std::vector<int> out;
  for (const auto& r : records) out.push_back(static_cast<int>(r.steps()));
  return out;
}

TEST(EpisodeLog, AppendedRecordsAreReadBackInOrderAndOnlyAsManyAsAsked) {
  ScratchDir dir("elog");
  const std::string path = dir.file("store.ckpt.episodes");
  {
    EpisodeLogWriter log(path, 0);
    for (int s : {4, 9, 100}) log.append(Record(s));
    EXPECT_EQ(log.records(), 3u);
  }
  std::vector<proto::EpisodeRecord> got;
  ASSERT_EQ(ReadEpisodeLog(path, 3, got), "");
  EXPECT_EQ(Steps(got), (std::vector<int>{4, 9, 100}));
  EXPECT_EQ(got[1].reward(0), 90.0);
  ASSERT_EQ(ReadEpisodeLog(path, 2, got), "");
  EXPECT_EQ(Steps(got), (std::vector<int>{4, 9}));
}

TEST(EpisodeLog, TruncatedCorruptedOrMissingRecordsAreRefusedByNumber) {
  ScratchDir dir("elog");
  const std::string path = dir.file("store.ckpt.episodes");
  {
    EpisodeLogWriter log(path, 0);
    for (int s : {4, 9, 100}) log.append(Record(s));
  }
  std::vector<proto::EpisodeRecord> got;
  EXPECT_NE(ReadEpisodeLog(path, 4, got).find("record 4 of 4 is missing"), std::string::npos);
  std::string bytes = ReadWholeFile(path).value();
  std::filesystem::resize_file(path, bytes.size() - 3);
  EXPECT_NE(ReadEpisodeLog(path, 3, got).find("record 3 of 3 is truncated"), std::string::npos);
  bytes[bytes.size() - 1] ^= 0x40;  // the last record's payload
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_NE(ReadEpisodeLog(path, 3, got).find("record 3 of 3: checksum mismatch"), std::string::npos);
  EXPECT_EQ(ReadEpisodeLog(path, 2, got), "");  // the first two are sound
  EXPECT_NE(ReadEpisodeLog(dir.file("absent"), 1, got).find("is missing"), std::string::npos);
}

TEST(EpisodeLog, ResumedWriterKeepsTheCountedRecordsAndDropsLaterOnes) {
  ScratchDir dir("elog");
  const std::string path = dir.file("store.ckpt.episodes");
  {
    EpisodeLogWriter log(path, 0);
    for (int s : {4, 9, 100}) log.append(Record(s));  // 100: its checkpoint never came
  }
  {
    EpisodeLogWriter log(path, 2);
    log.append(Record(5));
  }
  std::vector<proto::EpisodeRecord> got;
  ASSERT_EQ(ReadEpisodeLog(path, 3, got), "");
  EXPECT_EQ(Steps(got), (std::vector<int>{4, 9, 5}));
  EXPECT_THROW(EpisodeLogWriter(path, 4), UsageError);  // fewer records than counted
}

TEST(EpisodeLog, CheckpointCountingMoreRecordsThanTheLogHoldsFallsBackToThePreviousOne) {
  ScratchDir dir("elog");
  const std::string path = dir.file("store.ckpt");
  EpisodeLogWriter log(EpisodeLogPathFor(path), 0);
  CheckpointWriter writer(path);
  proto::StoreCheckpoint c;
  c.set_format_version(kCheckpointFormatVersion);
  log.append(Record(4));
  c.set_step(4);
  c.set_episodes_in_log(1);
  writer.write(c);
  c.set_step(9);
  c.set_episodes_in_log(2);  // its record was never appended
  writer.write(c);
  std::string why;
  const auto loaded = LoadLatestCheckpoint(path, &why);
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(loaded->step(), 4u);
  ASSERT_EQ(loaded->episodes_size(), 1);
  EXPECT_EQ(loaded->episodes(0).steps(), 4u);
  EXPECT_NE(why.find("record 2 of 2 is missing"), std::string::npos) << why;
}

}  // namespace
}  // namespace lamas
