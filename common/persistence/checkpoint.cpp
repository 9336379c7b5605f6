#include "common/persistence/checkpoint.hpp"

#include <array>
#include <cstring>
#include <limits>
#include <span>
#include <utility>

#include "common/core/error.hpp"
#include "common/core/sha256.hpp"
#include "common/persistence/atomic_file.hpp"
#include "common/persistence/episode_log.hpp"
#include "common/persistence/file_io.hpp"
#include "common/persistence/step_log.hpp"

namespace lamas {
namespace {

constexpr char kMagic[8] = {'L', 'A', 'M', 'A', 'S', 'C', 'K', 'P'};
constexpr std::size_t kVersionAt = 8;
constexpr std::size_t kLengthAt = 12;
constexpr std::size_t kChecksumAt = 20;

// "" when the file at `path` decodes, its episodes are in the log at
// `episode_log` and it passes `validate`, else why not.
std::string TryLoad(const std::string& path, const std::string& episode_log,
                    const std::vector<proto::StepRecord>& steps,
                    const CheckpointValidator& validate, std::optional<proto::StoreCheckpoint>& out,
                    int* steps_replayed = nullptr) {
  try {
    const std::optional<std::string> bytes = ReadWholeFile(path);
    if (!bytes) return "missing";
    proto::StoreCheckpoint checkpoint = DecodeCheckpoint(*bytes);
    // The lockstep steps logged after it (step_log.hpp).
    const int replayed = ReplayStepLog(checkpoint, steps);
    if (checkpoint.episodes_in_log() > 0) {
      std::vector<proto::EpisodeRecord> records;
      std::string why = ReadEpisodeLog(episode_log, checkpoint.episodes_in_log(), records);
      if (!why.empty()) return why;
      checkpoint.mutable_episodes()->Assign(records.begin(), records.end());
    }
    if (validate) {
      std::string problem = validate(checkpoint);
      if (!problem.empty()) return problem;
    }
    out = std::move(checkpoint);
    if (steps_replayed != nullptr) *steps_replayed = replayed;
    return "";
  } catch (const UsageError& e) {
    return e.what();
  }
}

}  // namespace

std::string EncodeCheckpoint(const proto::StoreCheckpoint& checkpoint) {
  const std::size_t size = checkpoint.ByteSizeLong();
  LAMAS_CHECK(size <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
              "checkpoint too large to encode");
  std::string out(kMagic, sizeof kMagic);
  PutLittleEndian(out, kCheckpointFormatVersion, 4);
  PutLittleEndian(out, size, 8);
  out.resize(kCheckpointHeaderSize + size);  // the checksum's place, then the payload's
  char* payload = out.data() + kCheckpointHeaderSize;
  LAMAS_CHECK(checkpoint.SerializeToArray(payload, static_cast<int>(size)),
              "checkpoint too large to encode");
  const auto digest = Sha256Digest(std::string_view(payload, size));
  std::memcpy(out.data() + kChecksumAt, digest.data(), digest.size());
  return out;
}

proto::StoreCheckpoint DecodeCheckpoint(std::string_view bytes) {
  if (bytes.size() < kCheckpointHeaderSize) {
    throw UsageError("truncated header (" + std::to_string(bytes.size()) + " of " +
                     std::to_string(kCheckpointHeaderSize) + " bytes)");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw UsageError("not a lamas checkpoint (bad magic)");
  }
  const std::uint64_t version = GetLittleEndian(bytes, kVersionAt, 4);
  if (version != kCheckpointFormatVersion) {
    throw UsageError("unsupported format version " + std::to_string(version) +
                     " (this build reads " + std::to_string(kCheckpointFormatVersion) + ")");
  }
  const std::uint64_t length = GetLittleEndian(bytes, kLengthAt, 8);
  const std::string_view payload = bytes.substr(kCheckpointHeaderSize);
  if (length > kMaxCheckpointPayload || length != payload.size()) {
    throw UsageError("payload length " + std::to_string(length) + " but " +
                     std::to_string(payload.size()) +
                     " bytes follow the header (file truncated or corrupted)");
  }
  const auto digest = Sha256Digest(payload);
  if (std::memcmp(digest.data(), bytes.data() + kChecksumAt, digest.size()) != 0) {
    throw UsageError("checksum mismatch (file truncated or corrupted)");
  }
  proto::StoreCheckpoint checkpoint;
  if (!checkpoint.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    throw UsageError("payload does not parse as a StoreCheckpoint");
  }
  if (checkpoint.format_version() != kCheckpointFormatVersion) {
    throw UsageError("payload format_version " + std::to_string(checkpoint.format_version()) +
                     ", expected " + std::to_string(kCheckpointFormatVersion));
  }
  return checkpoint;
}

std::string BackupPathFor(const std::string& path) { return path + ".prev"; }

CheckpointWriter::CheckpointWriter(std::string path, CheckpointValidator validate)
    : path_(std::move(path)), validate_(std::move(validate)) {}

void CheckpointWriter::write(const proto::StoreCheckpoint& checkpoint, bool sync) {
  bool keep_current = current_is_ours_;
  if (!current_is_ours_) {
    RemoveStaleTemporaries(path_);
    std::optional<proto::StoreCheckpoint> current;
    keep_current = TryLoad(path_, EpisodeLogPathFor(path_), ReadStepLog(StepLogPathFor(path_)),
                           validate_, current)
                       .empty();
  }
  ReplaceFileAtomically(path_, EncodeCheckpoint(checkpoint),
                        keep_current ? BackupPathFor(path_) : std::string(), sync);
  current_is_ours_ = true;
}

void WriteCheckpointAtomically(const std::string& path, const proto::StoreCheckpoint& checkpoint) {
  CheckpointWriter(path).write(checkpoint);
}

std::optional<proto::StoreCheckpoint> LoadLatestCheckpoint(const std::string& path,
                                                           std::string* why_rejected,
                                                           const CheckpointValidator& validate,
                                                           int* steps_replayed) {
  std::optional<proto::StoreCheckpoint> loaded;
  const std::string backup = BackupPathFor(path);
  std::string why;
  const std::string log = EpisodeLogPathFor(path);
  const std::string steps = StepLogPathFor(path);
  if (steps_replayed != nullptr) *steps_replayed = 0;
  std::string damage;
  const std::vector<proto::StepRecord> records = ReadStepLog(steps, &damage);
  if (!damage.empty()) {
    // Not what a crash leaves: resuming after the sound records would come back
    // behind the run, and the next append would cut the rest off.
    if (why_rejected) *why_rejected = damage;
    return std::nullopt;
  }
  const std::string first = TryLoad(path, log, records, validate, loaded, steps_replayed);
  if (!first.empty()) {
    const std::string second = TryLoad(backup, log, records, validate, loaded, steps_replayed);
    if (loaded) {
      why = "checkpoint " + path + ": " + first + "; using " + backup;
    } else if (first != "missing" || second != "missing") {
      why = "checkpoint " + path + ": " + first + "; checkpoint " + backup + ": " + second;
    }
  }
  if (why_rejected) *why_rejected = why;
  return loaded;
}

}  // namespace lamas
