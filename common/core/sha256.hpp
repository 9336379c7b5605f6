// File: sha256.hpp
// SHA-256 (FIPS 180-4), used for the probability-table fingerprint `table_sha256`
// and game hashes. Incremental: update() any number of times, then hex_digest().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace lamas {

class Sha256 {
 public:
  Sha256();
  void update(std::span<const std::uint8_t> bytes);
  void update(const std::string& text);
  // Appends each value as an IEEE-754 little-endian double.
  void update_doubles(std::span<const double> values);
  std::array<std::uint8_t, 32> digest();
  std::string hex_digest();

 private:
  // `blocks` consecutive 64-byte blocks.
  void compress(const std::uint8_t* block, std::size_t blocks);
  void compress_portable(const std::uint8_t* block);

  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

std::string Sha256Hex(const std::string& text);
// The raw digest of `bytes` (the persistence frames' checksum).
std::array<std::uint8_t, 32> Sha256Digest(std::string_view bytes);

}  // namespace lamas
