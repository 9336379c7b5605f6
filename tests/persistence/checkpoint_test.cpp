// The checkpoint file's claims (design section 4, issue 5): a restore is
// bit-exact, and every truncation, every corrupted byte, a crash before the
// rename and a checkpoint of another game are detected and refused while the
// previous good checkpoint stays loadable.
#include "common/persistence/checkpoint.hpp"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "common/core/sha256.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_games.hpp"
#include "common/persistence/atomic_file.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "tests/persistence/checkpoint_testing.hpp"

namespace lamas {
namespace {

using google::protobuf::util::MessageDifferencer;
using testing::LearnedTable;
using testing::SampleCheckpoint;
using testing::ScratchDir;

void WriteRaw(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::string ReadRaw(const std::string& path) { return ReadWholeFile(path).value(); }

class CheckpointTest : public ::testing::Test {
 protected:
  CheckpointTest()
      : game_(MakeGG1()),
        hash_(GameHash(*game_)),
        table_(LearnedTable(*game_, /*updates=*/2000, /*seed=*/7)),
        dir_("ckpt"),
        path_(dir_.file("store.ckpt")) {}

  proto::StoreCheckpoint at(std::uint64_t step) const { return SampleCheckpoint(table_, hash_, step); }
  CheckpointValidator validator() const {
    return [this](const proto::StoreCheckpoint& c) { return ValidateAgainst(c, table_, hash_); };
  }
  std::optional<std::uint64_t> loaded_step(std::string* why) const {
    auto loaded = LoadLatestCheckpoint(path_, why, validator());
    return loaded ? std::optional(loaded->step()) : std::nullopt;
  }

  GamePtr game_;
  std::string hash_;
  ProbabilityTable table_;
  ScratchDir dir_;
  std::string path_;
};

TEST_F(CheckpointTest, RestoredTableIsBitIdenticalAndEveryFieldSurvives) {
  ASSERT_NE(table_.sha256(), ProbabilityTable(*game_).sha256()) << "the table must have learned";
  WriteCheckpointAtomically(path_, at(42));
  std::string why = "unset";
  const auto loaded = LoadLatestCheckpoint(path_, &why, validator());
  ASSERT_TRUE(loaded.has_value()) << why;
  EXPECT_EQ(why, "");
  EXPECT_TRUE(MessageDifferencer::Equals(*loaded, at(42)));
  ProbabilityTable restored(*game_);
  RestoreTable(*loaded, restored);
  EXPECT_EQ(restored.sha256(), table_.sha256());
  for (AutomatonId id = 0; id < table_.num_automata(); ++id) {
    ASSERT_EQ(restored.entropy(id), table_.entropy(id)) << "automaton " << id;
  }
  // The table's entropy sum is a running sum, so only its rounding may differ.
  EXPECT_NEAR(restored.mean_entropy(), table_.mean_entropy(), 1e-12);
}

// The frame is magic, format version, payload length, the payload's SHA-256,
// then the message as protobuf serialises it: the file's bytes do not depend
// on how the encoder fills its buffer (files written before and after load).
TEST_F(CheckpointTest, TheFileIsTheFrameOfTheSerializedMessage) {
  const proto::StoreCheckpoint c = at(42);
  const std::string payload = c.SerializeAsString();
  ASSERT_GT(payload.size(), 1000u);
  const std::string encoded = EncodeCheckpoint(c);
  ASSERT_EQ(encoded.size(), kCheckpointHeaderSize + payload.size());
  EXPECT_EQ(encoded.substr(0, 8), std::string("LAMASCKP", 8));
  std::string version_and_length;
  for (int k = 0; k < 4; ++k)
    version_and_length += static_cast<char>((kCheckpointFormatVersion >> (8 * k)) & 0xff);
  for (int k = 0; k < 8; ++k)
    version_and_length += static_cast<char>((payload.size() >> (8 * k)) & 0xff);
  EXPECT_EQ(encoded.substr(8, 12), version_and_length);
  const auto digest = Sha256Digest(payload);
  EXPECT_EQ(encoded.substr(20, 32),
            std::string(reinterpret_cast<const char*>(digest.data()), digest.size()));
  EXPECT_EQ(encoded.substr(kCheckpointHeaderSize), payload);
}

TEST_F(CheckpointTest, NoFileMeansAFreshStartWithNoComplaint) {
  std::string why = "unset";
  EXPECT_FALSE(loaded_step(&why).has_value());
  EXPECT_EQ(why, "");
}

TEST_F(CheckpointTest, SecondWriteKeepsTheFirstAsPrev) {
  WriteCheckpointAtomically(path_, at(1));
  WriteCheckpointAtomically(path_, at(2));
  EXPECT_EQ(DecodeCheckpoint(ReadRaw(path_)).step(), 2u);
  EXPECT_EQ(DecodeCheckpoint(ReadRaw(BackupPathFor(path_))).step(), 1u);
}

TEST_F(CheckpointTest, EveryTruncationIsRefusedAndThePreviousIsUsed) {
  WriteCheckpointAtomically(path_, at(1));
  WriteCheckpointAtomically(path_, at(2));
  // Shortening in place, longest first, keeps every version a prefix of the file.
  for (std::size_t length = ReadRaw(path_).size(); length-- > 0;) {
    std::filesystem::resize_file(path_, length);
    std::string why;
    ASSERT_EQ(loaded_step(&why), std::optional<std::uint64_t>(1)) << "length " << length;
    ASSERT_NE(why.find("truncated"), std::string::npos) << why;
    ASSERT_NE(why.find("; using " + BackupPathFor(path_)), std::string::npos) << why;
  }
}

TEST_F(CheckpointTest, EveryCorruptedByteIsRefused) {
  const std::string full = EncodeCheckpoint(at(2));
  for (std::size_t i = 0; i < full.size(); ++i) {
    std::string bad = full;
    bad[i] = static_cast<char>(bad[i] ^ (1 << (i % 8)));
    ASSERT_THROW(DecodeCheckpoint(bad), UsageError) << "byte " << i;
  }
}

TEST_F(CheckpointTest, CorruptedPayloadNamesTheChecksumAndFallsBack) {
  WriteCheckpointAtomically(path_, at(1));
  WriteCheckpointAtomically(path_, at(2));
  std::string bad = ReadRaw(path_);
  bad[bad.size() / 2] ^= 0x40;
  WriteRaw(path_, bad);
  std::string why;
  EXPECT_EQ(loaded_step(&why), std::optional<std::uint64_t>(1));
  EXPECT_EQ(why, "checkpoint " + path_ + ": checksum mismatch (file truncated or corrupted); using " +
                     BackupPathFor(path_));
}

TEST_F(CheckpointTest, HeaderFaultsAreNamed) {
  std::string bad = EncodeCheckpoint(at(1));
  bad[0] = 'X';
  EXPECT_THROW(
      try { DecodeCheckpoint(bad); } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "not a lamas checkpoint (bad magic)");
        throw;
      },
      UsageError);
  bad = EncodeCheckpoint(at(1));
  bad[8] = 7;
  EXPECT_THROW(
      try { DecodeCheckpoint(bad); } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "unsupported format version 7 (this build reads 1)");
        throw;
      },
      UsageError);
}

TEST_F(CheckpointTest, ACrashBeforeTheRenameLeavesThePreviousCheckpointLoadable) {
  WriteCheckpointAtomically(path_, at(1));
  const std::string next = EncodeCheckpoint(at(2));
  const std::string stale = path_ + ".tmp.999999";
  WriteRaw(stale, next.substr(0, next.size() / 2));  // killed while writing step 2
  std::string why;
  EXPECT_EQ(loaded_step(&why), std::optional<std::uint64_t>(1));
  EXPECT_EQ(why, "");
  CheckpointWriter(path_).write(at(2));
  EXPECT_FALSE(std::filesystem::exists(stale)) << "the next writer removes what the dead one left";
  EXPECT_EQ(loaded_step(&why), std::optional<std::uint64_t>(2));
}

TEST_F(CheckpointTest, ACrashBetweenTheTwoRenamesLeavesThePrevLoadable) {
  WriteCheckpointAtomically(path_, at(1));
  std::filesystem::rename(path_, BackupPathFor(path_));  // path moved away, new one not yet in
  std::string why;
  EXPECT_EQ(loaded_step(&why), std::optional<std::uint64_t>(1));
  EXPECT_EQ(why, "checkpoint " + path_ + ": missing; using " + BackupPathFor(path_));
  WriteCheckpointAtomically(path_, at(2));
  EXPECT_EQ(DecodeCheckpoint(ReadRaw(BackupPathFor(path_))).step(), 1u)
      << "with no current file the backup is left alone";
}

TEST_F(CheckpointTest, WriterNeverRotatesACorruptFileOverAGoodBackup) {
  WriteCheckpointAtomically(path_, at(1));
  WriteCheckpointAtomically(path_, at(2));
  WriteRaw(path_, "garbage");
  CheckpointWriter writer(path_, validator());
  writer.write(at(3));
  EXPECT_EQ(DecodeCheckpoint(ReadRaw(BackupPathFor(path_))).step(), 1u);
  writer.write(at(4));
  EXPECT_EQ(DecodeCheckpoint(ReadRaw(BackupPathFor(path_))).step(), 3u);
  EXPECT_EQ(DecodeCheckpoint(ReadRaw(path_)).step(), 4u);
}

TEST_F(CheckpointTest, AnotherGamesCheckpointIsRefusedWithAMessage) {
  WriteCheckpointAtomically(path_, SampleCheckpoint(table_, "0123abcd", 1));
  std::string why;
  EXPECT_FALSE(loaded_step(&why).has_value());
  EXPECT_NE(why.find("game hash '0123abcd' is not this run's game (" + hash_ + ")"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find(BackupPathFor(path_) + ": missing"), std::string::npos) << why;
}

TEST_F(CheckpointTest, AnotherLayoutIsRefusedWithAMessage) {
  const GamePtr gg2 = MakeGG2();
  const proto::StoreCheckpoint other = SampleCheckpoint(ProbabilityTable(*gg2), hash_, 1);
  EXPECT_EQ(ValidateAgainst(other, table_, hash_).rfind("table layout differs", 0), 0u)
      << ValidateAgainst(other, table_, hash_);
}

TEST_F(CheckpointTest, BrokenProbabilityVectorsAreRefusedNamingTheAutomaton) {
  const auto refused = [&](auto mutate) {
    proto::StoreCheckpoint c = at(1);
    mutate(c);
    return ValidateAgainst(c, table_, hash_);
  };
  const std::int32_t first_of_3 = table_.offsets()[3];
  EXPECT_EQ(refused([&](auto& c) { c.set_probabilities(first_of_3, std::nan("")); })
                .rfind("automaton 3 (probabilities ", 0),
            0u);
  EXPECT_NE(refused([&](auto& c) { c.set_probabilities(first_of_3, 1.5); }).find("outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(refused([&](auto& c) { c.set_probabilities(first_of_3, 0.0); }).find("sums to"),
            std::string::npos);
  EXPECT_EQ(refused([&](auto& c) { c.add_probabilities(0.5); }),
            "holds " + std::to_string(table_.num_probabilities() + 1) + " probabilities, expected " +
                std::to_string(table_.num_probabilities()));
  EXPECT_EQ(refused([&](auto& c) { c.set_table_sha256("00"); }),
            "table_sha256 does not match its probabilities");
  EXPECT_EQ(refused([&](auto& c) { c.set_k(INFINITY); }), "K is not finite");
  EXPECT_EQ(refused([](auto&) {}), "");
}

TEST_F(CheckpointTest, PositionsOutsideTheGameAreRefused) {
  proto::StoreCheckpoint c = at(1);
  EXPECT_EQ(ValidatePositions(c, *game_), "");
  c.set_dummy_positions(0, game_->num_states());
  EXPECT_EQ(ValidatePositions(c, *game_), "dummy group 0 position " +
                                              std::to_string(game_->num_states()) +
                                              " is not a state of the game (0.." +
                                              std::to_string(game_->num_states() - 1) + ")");
  c.set_dummy_positions(0, 1);
  c.set_old_state(-7);
  EXPECT_NE(ValidatePositions(c, *game_).find("old_state -7"), std::string::npos);
}

TEST_F(CheckpointTest, AnUnwritableDirectoryIsAUsageErrorNamingThePath) {
  const std::string bad = dir_.file("no/such/dir/store.ckpt");
  try {
    WriteCheckpointAtomically(bad, at(1));
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lamas
