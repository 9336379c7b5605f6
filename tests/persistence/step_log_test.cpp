// The lockstep store's step log (common/persistence/step_log.hpp): records
// replay in order over the checkpoint they follow (older ones skipped, a gap or
// another run's record ends the replay), a torn last frame ends the log and is
// cut off before the next append, a record damaged before the end is refused,
// a full checkpoint empties it, and the loader hands back the checkpoint of the
// last step logged.
#include "common/persistence/step_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/persistence/atomic_file.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "tests/persistence/checkpoint_testing.hpp"

namespace lamas {
namespace {

using testing::ScratchDir;

// A full checkpoint of a four-value table at `version`.
proto::StoreCheckpoint Full(std::uint64_t version) {
  proto::StoreCheckpoint c;
  c.set_format_version(kCheckpointFormatVersion);
  c.set_run_id(7);
  c.set_game_hash("g");
  c.set_algorithm("proposed");
  c.set_num_automata(2);
  c.set_layout_sha256("layout");
  c.set_version(version);
  for (double p : {0.5, 0.5, 0.25, 0.75}) c.add_probabilities(p);
  return c;
}

// Step `version - 1`'s record: automaton 1 (values 2 and 3) becomes (p, 1 - p).
proto::StepRecord Step(std::uint64_t version, double p, std::uint64_t run_id = 7) {
  proto::StepRecord r;
  r.mutable_header()->set_run_id(run_id);
  r.mutable_header()->set_version(version);
  r.mutable_header()->set_step(version);
  r.add_changed_first(2);
  r.add_changed_count(2);
  r.add_changed_values(p);
  r.add_changed_values(1 - p);
  return r;
}

// A step log in `dir` holding the records of steps 11 and 12.
std::string TwoStepLog(const ScratchDir& dir) {
  const std::string path = dir.file("store.ckpt.steps");
  StepLogWriter log(path);
  log.append(Step(11, 0.3));
  log.append(Step(12, 0.4));
  return path;
}

std::vector<double> Probabilities(const proto::StoreCheckpoint& c) {
  return {c.probabilities().begin(), c.probabilities().end()};
}

TEST(StepLog, RecordsFollowingTheCheckpointReplayInOrderAndKeepItsRunConstants) {
  proto::StoreCheckpoint c = Full(10);
  EXPECT_EQ(ReplayStepLog(c, {Step(9, 0.9), Step(10, 0.1), Step(11, 0.3), Step(12, 0.4)}), 2);
  EXPECT_EQ(c.version(), 12u);
  EXPECT_EQ(c.step(), 12u);
  EXPECT_EQ(Probabilities(c), (std::vector<double>{0.5, 0.5, 0.4, 0.6}));
  EXPECT_EQ(c.game_hash(), "g");
  EXPECT_EQ(c.algorithm(), "proposed");
  EXPECT_EQ(c.layout_sha256(), "layout");
  EXPECT_EQ(c.format_version(), kCheckpointFormatVersion);
  // The fingerprint is the replayed table's.
  EXPECT_EQ(c.table_sha256(), ProbabilityHash(c));
  EXPECT_FALSE(c.table_sha256().empty());
}

TEST(StepLog, AGapAnotherRunOrAValueOutsideTheTableEndsTheReplay) {
  proto::StoreCheckpoint gap = Full(10);
  EXPECT_EQ(ReplayStepLog(gap, {Step(11, 0.3), Step(13, 0.4)}), 1);
  EXPECT_EQ(gap.version(), 11u);
  proto::StoreCheckpoint other = Full(10);
  EXPECT_EQ(ReplayStepLog(other, {Step(11, 0.3, /*run_id=*/8)}), 0);
  EXPECT_EQ(Probabilities(other), Probabilities(Full(10)));
  proto::StoreCheckpoint outside = Full(10);
  proto::StepRecord past_the_end = Step(11, 0.3);
  past_the_end.set_changed_first(0, 3);
  EXPECT_EQ(ReplayStepLog(outside, {past_the_end}), 0);
}

TEST(StepLog, ATornLastFrameEndsTheLogAndIsCutOffBeforeTheNextAppend) {
  ScratchDir dir("slog");
  const std::string path = TwoStepLog(dir);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 5);  // a crash inside the second append
  std::string damage = "unset";
  ASSERT_EQ(ReadStepLog(path, &damage).size(), 1u);
  EXPECT_EQ(damage, "");  // torn, not damaged
  {
    StepLogWriter log(path);
    log.append(Step(12, 0.6));
  }
  const std::vector<proto::StepRecord> records = ReadStepLog(path);
  ASSERT_EQ(records.size(), 2u);
  proto::StoreCheckpoint c = Full(10);
  EXPECT_EQ(ReplayStepLog(c, records), 2);
  EXPECT_EQ(Probabilities(c), (std::vector<double>{0.5, 0.5, 0.6, 0.4}));
}

// A byte of `path` at `offset` flipped.
void FlipByte(const std::string& path, std::uintmax_t offset) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekg(static_cast<std::streamoff>(offset));
  const char byte = static_cast<char>(file.get());
  file.seekp(static_cast<std::streamoff>(offset));
  file.put(static_cast<char>(byte ^ 0x20));
}

TEST(StepLog, ALastRecordWhoseChecksumFailsIsATornWriteNotDamage) {
  ScratchDir dir("slog");
  const std::string path = TwoStepLog(dir);
  FlipByte(path,
           std::filesystem::file_size(path) - 1);  // a power loss's stale block in the last frame
  std::string damage = "unset";
  EXPECT_EQ(ReadStepLog(path, &damage).size(), 1u);
  EXPECT_EQ(damage, "");
}

TEST(StepLog, ARecordDamagedBeforeTheEndIsRefusedNamingItAndTheCutThatResumesBeforeIt) {
  ScratchDir dir("slog");
  const std::string path = dir.file("store.ckpt");
  const std::string steps = StepLogPathFor(path);
  WriteCheckpointAtomically(path, Full(10));
  {
    StepLogWriter log(steps);
    log.append(Step(11, 0.3));
  }
  const auto first_end = std::filesystem::file_size(steps);
  {
    StepLogWriter log(steps);
    log.append(Step(12, 0.4));
    log.append(Step(13, 0.45));
  }
  FlipByte(steps, first_end + 40);  // inside record 2's payload, record 3 after it

  std::string damage;
  EXPECT_EQ(ReadStepLog(steps, &damage).size(), 1u);
  EXPECT_NE(damage.find("step record 2 is corrupted (its checksum does not match)"),
            std::string::npos)
      << damage;
  const std::string cut = "truncate -s " + std::to_string(first_end) + " " + steps;
  EXPECT_NE(damage.find(cut), std::string::npos) << damage;

  std::string why;
  int replayed = -1;
  EXPECT_FALSE(LoadLatestCheckpoint(path, &why, {}, &replayed));  // not resumed behind the run
  EXPECT_EQ(why, damage);

  std::filesystem::resize_file(steps, first_end);  // what the message says to do
  const std::optional<proto::StoreCheckpoint> loaded =
      LoadLatestCheckpoint(path, &why, {}, &replayed);
  ASSERT_TRUE(loaded) << why;
  EXPECT_EQ(loaded->version(), 11u);
  EXPECT_EQ(replayed, 1);
}

TEST(StepLog, TheLoaderReplaysTheLogOverTheCheckpointAndAFullCheckpointEmptiesIt) {
  ScratchDir dir("slog");
  const std::string path = dir.file("store.ckpt");
  WriteCheckpointAtomically(path, Full(10));
  StepLogWriter log(StepLogPathFor(path));
  log.append(Step(11, 0.3));
  log.append(Step(12, 0.4));
  int replayed = -1;
  std::string why;
  std::optional<proto::StoreCheckpoint> loaded = LoadLatestCheckpoint(path, &why, {}, &replayed);
  ASSERT_TRUE(loaded) << why;
  EXPECT_EQ(replayed, 2);
  EXPECT_EQ(loaded->version(), 12u);
  EXPECT_EQ(Probabilities(*loaded), (std::vector<double>{0.5, 0.5, 0.4, 0.6}));

  proto::StoreCheckpoint full = *loaded;
  WriteCheckpointAtomically(path, full);
  log.restart();
  EXPECT_TRUE(ReadStepLog(StepLogPathFor(path)).empty());
  loaded = LoadLatestCheckpoint(path, &why, {}, &replayed);
  ASSERT_TRUE(loaded) << why;
  EXPECT_EQ(replayed, 0);
  EXPECT_EQ(loaded->version(), 12u);
}

}  // namespace
}  // namespace lamas
