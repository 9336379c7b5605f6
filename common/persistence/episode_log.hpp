// File: episode_log.hpp
// A checkpointed run's finished episodes, kept beside the checkpoint in
// `<checkpoint>.episodes`: a per-step checkpoint that rewrote every record
// grew with the run (47 kB and 0.5 ms per step after 1000 GG1 episodes). The
// log is append-only, one frame per record:
//   payload length (u32 LE) | SHA-256 of the payload (32 bytes) | proto::EpisodeRecord
// A checkpoint says how many records it covers (episodes_in_log); the log may
// hold more (appended before a checkpoint that never came), never fewer, and
// the writer appends a run's records before the checkpoint that counts them.
//
//   EpisodeLogWriter log(EpisodeLogPathFor(path), /*keep=*/resumed.episodes_in_log());
//   log.append(record);                       // each finished episode
//   std::vector<proto::EpisodeRecord> records;
//   std::string why = ReadEpisodeLog(EpisodeLogPathFor(path), n, records);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/persistence/file_io.hpp"
#include "common/proto/checkpoint.pb.h"

namespace lamas {

std::string EpisodeLogPathFor(const std::string& checkpoint_path);  // path + ".episodes"

// The first `count` records of the log at `path`: "" when they are all there
// and sound, else why not (missing file, a truncated or corrupted frame, too
// few records). Records past `count` are not read.
std::string ReadEpisodeLog(const std::string& path, std::uint64_t count,
                           std::vector<proto::EpisodeRecord>& out);

class EpisodeLogWriter {
 public:
  // Keeps the first `keep` records of the log at `path` (0: starts it afresh)
  // and appends after them. Throws UsageError (naming the file) when it
  // cannot, or when the log holds fewer than `keep` sound records.
  EpisodeLogWriter(std::string path, std::uint64_t keep);

  void append(const proto::EpisodeRecord& record);
  // fsync: the appended records survive a power loss too.
  void sync();
  std::uint64_t records() const { return records_; }

 private:
  std::string path_;
  Fd fd_;
  std::uint64_t records_;
};

}  // namespace lamas
