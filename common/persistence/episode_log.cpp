#include "common/persistence/episode_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <optional>
#include <span>

#include "common/core/error.hpp"
#include "common/core/sha256.hpp"
#include "common/persistence/atomic_file.hpp"

namespace lamas {
namespace {

constexpr std::size_t kFrameHeader = 4 + 32;
// A record is a handful of numbers; a larger length is corruption.
constexpr std::uint32_t kMaxRecordBytes = 1u << 20;

// Parses frames from the start of `bytes` until `count` records are read;
// returns the offset after the last one, or "why" in `why`.
std::size_t ParseFrames(std::string_view bytes, std::uint64_t count, std::vector<proto::EpisodeRecord>* out,
                        std::string& why) {
  std::size_t at = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::string where = "record " + std::to_string(i + 1) + " of " + std::to_string(count);
    if (bytes.size() - at < kFrameHeader) {
      why = where + " is missing (log truncated)";
      return at;
    }
    const auto length = static_cast<std::uint32_t>(GetLittleEndian(bytes, at, 4));
    if (length > kMaxRecordBytes || bytes.size() - at - kFrameHeader < length) {
      why = where + " is truncated or corrupted (length " + std::to_string(length) + ")";
      return at;
    }
    const std::string_view payload = bytes.substr(at + kFrameHeader, length);
    const auto digest = Sha256Digest(payload);
    if (std::memcmp(digest.data(), bytes.data() + at + 4, digest.size()) != 0) {
      why = where + ": checksum mismatch (log corrupted)";
      return at;
    }
    if (out != nullptr) {
      proto::EpisodeRecord record;
      if (!record.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
        why = where + " does not parse as an EpisodeRecord";
        return at;
      }
      out->push_back(std::move(record));
    }
    at += kFrameHeader + length;
  }
  return at;
}

}  // namespace

std::string EpisodeLogPathFor(const std::string& checkpoint_path) { return checkpoint_path + ".episodes"; }

std::string ReadEpisodeLog(const std::string& path, std::uint64_t count, std::vector<proto::EpisodeRecord>& out) {
  try {
    const std::optional<std::string> bytes = ReadWholeFile(path);
    if (!bytes) return "episode log " + path + " is missing (" + std::to_string(count) + " records expected)";
    std::string why;
    std::vector<proto::EpisodeRecord> records;
    ParseFrames(*bytes, count, &records, why);
    if (!why.empty()) return "episode log " + path + ": " + why;
    out = std::move(records);
    return "";
  } catch (const UsageError& e) {
    return e.what();
  }
}

EpisodeLogWriter::EpisodeLogWriter(std::string path, std::uint64_t keep)
    : path_(std::move(path)), fd_(-1), records_(keep) {
  std::size_t end = 0;
  if (keep > 0) {
    const std::optional<std::string> bytes = ReadWholeFile(path_);
    std::string why = bytes ? "" : "missing";
    if (bytes) end = ParseFrames(*bytes, keep, nullptr, why);
    if (!why.empty()) throw UsageError("episode log " + path_ + ": " + why);
  }
  fd_ = Fd(::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644));
  if (fd_.get() < 0) FailSystem(path_, "open");
  // Records past `keep` belong to checkpoints that were never written.
  if (::ftruncate(fd_.get(), static_cast<off_t>(end)) != 0) FailSystem(path_, "ftruncate");
  if (::lseek(fd_.get(), static_cast<off_t>(end), SEEK_SET) < 0) FailSystem(path_, "lseek");
}

void EpisodeLogWriter::append(const proto::EpisodeRecord& record) {
  std::string payload;
  LAMAS_CHECK(record.SerializeToString(&payload), "an episode record encodes");
  std::string frame;
  frame.reserve(kFrameHeader + payload.size());
  PutLittleEndian(frame, payload.size(), 4);
  const auto digest = Sha256Digest(payload);
  frame.append(reinterpret_cast<const char*>(digest.data()), digest.size());
  frame += payload;
  WriteAll(fd_.get(), frame, path_);
  ++records_;
}

void EpisodeLogWriter::sync() {
  if (::fsync(fd_.get()) != 0) FailSystem(path_, "fsync");
}

}  // namespace lamas
