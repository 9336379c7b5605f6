// File: checkpoint.hpp
// The automata store's checkpoint file (design section 4, issue 5): a
// proto::StoreCheckpoint (common/proto/checkpoint.proto) behind a fixed frame
//   magic "LAMASCKP" (8 bytes) | format version (u32 LE) | payload length (u64 LE)
//   | SHA-256 of the payload (32 bytes) | payload
// so that truncation and corruption are both detected before parsing. Writes are
// atomic (atomic_file.hpp) and keep the previous good file as `path.prev`, so a
// crash at any point leaves a loadable checkpoint; the loader tries `path`, then
// `path.prev`, and says why it refused one. Between a lockstep store's full
// checkpoints its steps go to a log beside them (step_log.hpp), which the loader
// replays.
//
// Example (the store):
//   CheckpointWriter writer("run/store.ckpt");
//   proto::StoreCheckpoint ckpt = CheckpointFromTable(table, game_hash);
//   ckpt.set_step(step);  ...
//   writer.write(ckpt);
//   // after a restart:
//   std::string why;
//   auto loaded = LoadLatestCheckpoint("run/store.ckpt", &why, [&](const auto& c) {
//     return ValidateAgainst(c, table, game_hash);
//   });
//   if (!why.empty()) log(why);   // e.g. "...: checksum mismatch ...; using ...prev"
//   if (loaded) RestoreTable(*loaded, table);
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "common/proto/checkpoint.pb.h"

namespace lamas {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;
inline constexpr std::size_t kCheckpointHeaderSize = 8 + 4 + 8 + 32;
// A larger payload length in a header is refused before anything is allocated.
inline constexpr std::uint64_t kMaxCheckpointPayload = std::uint64_t{1} << 32;

// The frame around the encoded message.
std::string EncodeCheckpoint(const proto::StoreCheckpoint& checkpoint);
// Checks magic, versions, length and checksum, then parses. Throws UsageError
// with what is wrong, e.g. "checksum mismatch (file truncated or corrupted)".
proto::StoreCheckpoint DecodeCheckpoint(std::string_view bytes);

std::string BackupPathFor(const std::string& path);  // path + ".prev"

// Semantic checks on a decoded checkpoint: "" when acceptable, else what is wrong.
using CheckpointValidator = std::function<std::string(const proto::StoreCheckpoint&)>;

// A long-lived writer of one checkpoint path. Before its first write it checks
// that the current `path` is a sound checkpoint (frame, checksum and, when given,
// `validate`) and only then keeps it as `path.prev`: a corrupted file never
// replaces a good backup. Later writes trust the file this writer wrote itself.
// Its first write also removes `path.tmp.*` left by writers killed mid-write.
class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::string path, CheckpointValidator validate = {});
  // Throws UsageError (naming the path) when the file cannot be written.
  // `sync`: as ReplaceFileAtomically's (false: safe against process death only).
  void write(const proto::StoreCheckpoint& checkpoint, bool sync = true);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  CheckpointValidator validate_;
  bool current_is_ours_ = false;
};

// One-shot form of CheckpointWriter (it re-checks the current file each call).
void WriteCheckpointAtomically(const std::string& path, const proto::StoreCheckpoint& checkpoint);

// The newest acceptable checkpoint among `path` and `path.prev`. `why_rejected`
// (may be null) receives one line naming each refused or missing file, e.g.
//   "checkpoint run/store.ckpt: checksum mismatch (file truncated or
//    corrupted); using run/store.ckpt.prev"
// and is empty when `path` itself was used. nullopt with an empty reason: no
// checkpoint exists (a fresh start); with a reason: every file was refused.
// The lockstep steps logged after the checkpoint file (`path`.steps,
// step_log.hpp) are replayed over it first: the result is the checkpoint of the
// last step logged, and `steps_replayed` (when given) says how many there were.
// A step log damaged before its end (not a torn last append) is refused: nullopt
// with the reason naming the record.
std::optional<proto::StoreCheckpoint> LoadLatestCheckpoint(const std::string& path,
                                                           std::string* why_rejected,
                                                           const CheckpointValidator& validate = {},
                                                           int* steps_replayed = nullptr);

}  // namespace lamas
