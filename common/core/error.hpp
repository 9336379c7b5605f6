// File: error.hpp
// The two kinds of failure in lamas.
//
// * UsageError: bad input at an edge (a flag, a game file, a checkpoint, a wire
//   message). It carries a one-line message a user can act on; `main` catches it,
//   prints it and exits with code 2.
// * LAMAS_CHECK: a broken contract inside the engine (a programming error). It
//   throws ContractViolation with file and line; it stays on in every build.
#pragma once

#include <stdexcept>
#include <string>

namespace lamas {

inline constexpr int kUsageExitCode = 2;

class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

class ContractViolation : public std::logic_error {
 public:
  explicit ContractViolation(const std::string& message) : std::logic_error(message) {}
};

[[noreturn]] void FailContract(const char* condition, const char* file, int line,
                               const std::string& detail);

}  // namespace lamas

#define LAMAS_CHECK(condition, detail)                                        \
  do {                                                                        \
    if (!(condition)) ::lamas::FailContract(#condition, __FILE__, __LINE__, detail); \
  } while (false)
