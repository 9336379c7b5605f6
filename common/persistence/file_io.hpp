// File: file_io.hpp
// What the persistence files share: a descriptor closed on every path out,
// complete writes, failures as one UsageError that names the file and the
// system call, and the little-endian integers of their frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace lamas {

[[noreturn]] void FailSystem(const std::string& path, const char* what);

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd();
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

// Writes all of `bytes` (retrying short writes and EINTR); FailSystem on error.
void WriteAll(int fd, std::string_view bytes, const std::string& path);

// Appends the low `bytes` bytes of `value`, least significant first.
void PutLittleEndian(std::string& out, std::uint64_t value, int bytes);
// Reads `bytes` bytes at `at` (the caller checked the size), least significant first.
std::uint64_t GetLittleEndian(std::string_view in, std::size_t at, int bytes);

}  // namespace lamas
