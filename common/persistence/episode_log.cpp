#include "common/persistence/episode_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <optional>

#include "common/core/error.hpp"
#include "common/persistence/atomic_file.hpp"
#include "common/persistence/frames.hpp"

namespace lamas {
namespace {

// A record is a handful of numbers; a larger length is corruption.
constexpr std::uint32_t kMaxRecordBytes = 1u << 20;

std::size_t ParseRecords(std::string_view bytes, std::uint64_t count,
                         std::vector<proto::EpisodeRecord>* out, std::string& why) {
  return ParseFrames(bytes, count, kMaxRecordBytes, "an EpisodeRecord", out, why);
}

}  // namespace

std::string EpisodeLogPathFor(const std::string& checkpoint_path) { return checkpoint_path + ".episodes"; }

std::string ReadEpisodeLog(const std::string& path, std::uint64_t count, std::vector<proto::EpisodeRecord>& out) {
  try {
    const std::optional<std::string> bytes = ReadWholeFile(path);
    if (!bytes) return "episode log " + path + " is missing (" + std::to_string(count) + " records expected)";
    std::string why;
    std::vector<proto::EpisodeRecord> records;
    ParseRecords(*bytes, count, &records, why);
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
    if (bytes) end = ParseRecords(*bytes, keep, nullptr, why);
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
  WriteAll(fd_.get(), Frame(payload), path_);
  ++records_;
}

void EpisodeLogWriter::sync() {
  if (::fsync(fd_.get()) != 0) FailSystem(path_, "fsync");
}

}  // namespace lamas
