#include "common/persistence/step_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <limits>
#include <optional>

#include "common/core/error.hpp"
#include "common/persistence/atomic_file.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/persistence/frames.hpp"

namespace lamas {
namespace {

// A step of the largest tables changes every automaton: a record is at most
// about a checkpoint.
constexpr std::uint32_t kMaxStepRecordBytes = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

// The records from the start of `bytes` and the offset after the last sound
// one; `why` (when given) says what is wrong with the first unsound frame.
std::size_t ParseSteps(std::string_view bytes, std::vector<proto::StepRecord>* out,
                       std::string* why = nullptr) {
  std::string problem;  // a torn or corrupted frame ends the log
  const std::size_t end = ParseFrames(bytes, kAll, kMaxStepRecordBytes, "a StepRecord", out,
                                      problem, /*stop_quietly=*/true);
  if (why != nullptr) *why = problem;
  return end;
}

// The bytes of `bytes` after the unsound frame at `at`, as far as its length
// field tells (0 when the frame runs to the end: what a torn append leaves).
std::size_t BytesAfterFrame(std::string_view bytes, std::size_t at) {
  if (bytes.size() - at < kFrameHeader) return 0;
  const std::uint64_t length = GetLittleEndian(bytes, at, 4);
  const std::uint64_t left = bytes.size() - at - kFrameHeader;
  return left > length ? static_cast<std::size_t>(left - length) : 0;
}

// Whether `r` can be applied over `c`: the same run, only the fields a step
// changes, and changed values inside the table.
bool Fits(const proto::StoreCheckpoint& c, const proto::StepRecord& r) {
  const proto::StoreCheckpoint& h = r.header();
  if (h.run_id() != c.run_id() || h.probabilities_size() != 0 || h.num_automata() != 0 ||
      h.config_size() != 0) {
    return false;
  }
  if (r.changed_first_size() != r.changed_count_size()) return false;
  std::uint64_t values = 0;
  for (int i = 0; i < r.changed_first_size(); ++i) {
    const std::uint64_t end = std::uint64_t{r.changed_first(i)} + r.changed_count(i);
    if (end > static_cast<std::uint64_t>(c.probabilities_size())) return false;
    values += r.changed_count(i);
  }
  return values == static_cast<std::uint64_t>(r.changed_values_size());
}

}  // namespace

std::string StepLogPathFor(const std::string& checkpoint_path) {
  return checkpoint_path + ".steps";
}

std::vector<proto::StepRecord> ReadStepLog(const std::string& path, std::string* damage) {
  std::vector<proto::StepRecord> records;
  if (damage != nullptr) damage->clear();
  const std::optional<std::string> bytes = ReadWholeFile(path);
  if (!bytes) return records;
  std::string why;
  const std::size_t end = ParseSteps(*bytes, &records, &why);
  // An append is the only write, so a crash can tear only the last frame;
  // an unsound frame with more of the log after it is damage.
  const std::size_t after = end < bytes->size() ? BytesAfterFrame(*bytes, end) : 0;
  if (damage != nullptr && after > 0) {
    const char* what = why.find("checksum") != std::string::npos
                           ? "its checksum does not match"
                           : "it does not parse as a step record";
    *damage =
        path + ": step record " + std::to_string(records.size() + 1) + " is corrupted (" + what +
        ") and " + std::to_string(after) +
        " bytes of the log follow it, so the steps logged after it cannot be replayed; to resume "
        "from the step before it, cut the log there: truncate -s " +
        std::to_string(end) + " " + path;
  }
  return records;
}

int ReplayStepLog(proto::StoreCheckpoint& checkpoint,
                  const std::vector<proto::StepRecord>& records) {
  int applied = 0;
  for (const proto::StepRecord& r : records) {
    if (r.header().version() <= checkpoint.version()) continue;
    if (r.header().version() != checkpoint.version() + 1 || !Fits(checkpoint, r)) break;
    proto::StoreCheckpoint next = r.header();
    // The run's constants, which a record leaves out.
    next.set_format_version(checkpoint.format_version());
    next.set_game_hash(checkpoint.game_hash());
    next.set_algorithm(checkpoint.algorithm());
    next.set_seed(checkpoint.seed());
    next.set_num_automata(checkpoint.num_automata());
    next.set_layout_sha256(checkpoint.layout_sha256());
    next.mutable_config()->Swap(checkpoint.mutable_config());
    next.set_partition(checkpoint.partition());
    next.set_partitions(checkpoint.partitions());
    google::protobuf::RepeatedField<double> probabilities;
    probabilities.Swap(checkpoint.mutable_probabilities());
    checkpoint = std::move(next);
    double* values = probabilities.mutable_data();
    int value = 0;
    for (int i = 0; i < r.changed_first_size(); ++i) {
      for (std::uint32_t k = 0; k < r.changed_count(i); ++k)
        values[r.changed_first(i) + k] = r.changed_values(value++);
    }
    checkpoint.mutable_probabilities()->Swap(&probabilities);
    ++applied;
  }
  // Records leave the table's fingerprint out (the whole table's SHA-256 each
  // step would cost what the log saves on a large table).
  if (applied > 0) checkpoint.set_table_sha256(ProbabilityHash(checkpoint));
  return applied;
}

StepLogWriter::StepLogWriter(std::string path) : path_(std::move(path)), fd_(-1) {
  std::size_t end = 0;
  if (const std::optional<std::string> bytes = ReadWholeFile(path_))
    end = ParseSteps(*bytes, nullptr);
  fd_ = Fd(::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644));
  if (fd_.get() < 0) FailSystem(path_, "open");
  // A torn last frame (a crash inside an append) would hide what follows it.
  if (::ftruncate(fd_.get(), static_cast<off_t>(end)) != 0) FailSystem(path_, "ftruncate");
  if (::lseek(fd_.get(), static_cast<off_t>(end), SEEK_SET) < 0) FailSystem(path_, "lseek");
  empty_ = end == 0;
}

void StepLogWriter::append(const proto::StepRecord& record) {
  std::string payload;
  LAMAS_CHECK(record.SerializeToString(&payload), "a step record encodes");
  WriteAll(fd_.get(), Frame(payload), path_);
  empty_ = false;
}

void StepLogWriter::restart() {
  if (empty_) return;  // a store writing only full checkpoints never touches it
  if (::ftruncate(fd_.get(), 0) != 0) FailSystem(path_, "ftruncate");
  if (::lseek(fd_.get(), 0, SEEK_SET) < 0) FailSystem(path_, "lseek");
  empty_ = true;
}

void StepLogWriter::sync() {
  if (::fsync(fd_.get()) != 0) FailSystem(path_, "fsync");
}

}  // namespace lamas
