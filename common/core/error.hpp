// File: error.hpp
// The kinds of failure in lamas.
//
// * UsageError: a refusal. Bad input at an edge (a flag, a game file, a
//   checkpoint, a game hash or protocol version on the wire). It carries a
//   one-line message a user can act on; `main` catches it, prints it and exits
//   with code 2. A supervisor never restarts a refused process: it would be
//   refused again.
// * ParameterError: a UsageError of the engine that names a run parameter
//   (RunConfig's member name, e.g. "a must be in (0, 1], got 0"), not a flag:
//   the CLI rewrites it with the flag of that parameter ("--a must be ...").
// * RuntimeFailure: the configuration is fine but the run could not go on (a
//   DDS entity could not be created, peers never came, the store was lost).
//   `main` prints it and exits with code 3; a supervisor restarts the process.
// * LAMAS_CHECK: a broken contract inside the engine (a programming error). It
//   throws ContractViolation with file and line; it stays on in every build.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace lamas {

inline constexpr int kUsageExitCode = 2;
inline constexpr int kRuntimeFailureExitCode = 3;

class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

class ParameterError : public UsageError {
 public:
  // what() is "<parameter> <problem>".
  ParameterError(std::string parameter, const std::string& problem)
      : UsageError(parameter + " " + problem), parameter_(std::move(parameter)), problem_(problem) {}
  const std::string& parameter() const { return parameter_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string parameter_;
  std::string problem_;
};

class RuntimeFailure : public std::runtime_error {
 public:
  explicit RuntimeFailure(const std::string& message) : std::runtime_error(message) {}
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
