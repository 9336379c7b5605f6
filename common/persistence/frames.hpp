// File: frames.hpp
// The append-only logs beside the checkpoint (episode_log.hpp, step_log.hpp)
// frame each record as
//   payload length (u32 LE) | SHA-256 of the payload (32 bytes) | payload
// so that a truncated or corrupted tail is found before anything is parsed.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/sha256.hpp"
#include "common/persistence/file_io.hpp"

namespace lamas {

inline constexpr std::size_t kFrameHeader = 4 + 32;

// `payload` framed, ready to append.
inline std::string Frame(std::string_view payload) {
  std::string frame;
  frame.reserve(kFrameHeader + payload.size());
  PutLittleEndian(frame, payload.size(), 4);
  const auto digest = Sha256Digest(payload);
  frame.append(reinterpret_cast<const char*>(digest.data()), digest.size());
  frame += payload;
  return frame;
}

// Parses frames of `Record` (`kind` names it in messages) from the start of
// `bytes` until `count` are read (or, with `stop_quietly`, until the first
// frame that is missing or unsound); returns the offset after the last sound
// one. Otherwise `why` says what is wrong with the first unsound one.
template <class Record>
std::size_t ParseFrames(std::string_view bytes, std::uint64_t count, std::uint32_t max_bytes,
                        const char* kind, std::vector<Record>* out, std::string& why,
                        bool stop_quietly = false) {
  std::size_t at = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    if (stop_quietly && bytes.size() == at) return at;
    const std::string where = "record " + std::to_string(i + 1) + " of " + std::to_string(count);
    if (bytes.size() - at < kFrameHeader) {
      why = where + " is missing (log truncated)";
      return at;
    }
    const auto length = static_cast<std::uint32_t>(GetLittleEndian(bytes, at, 4));
    if (length > max_bytes || bytes.size() - at - kFrameHeader < length) {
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
      Record record;
      if (!record.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
        why = where + " does not parse as " + kind;
        return at;
      }
      out->push_back(std::move(record));
    }
    at += kFrameHeader + length;
  }
  return at;
}

}  // namespace lamas
