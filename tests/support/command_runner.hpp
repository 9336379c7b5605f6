// File: command_runner.hpp
// Runs a real executable for multi-process and CLI tests and captures its exit
// code, stdout and stderr (through files in a private temporary directory, which
// is removed with the runner).
#pragma once

#include <string>

namespace lamas::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A fresh directory under $TMPDIR, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Runs `command` through /bin/sh; stdin is /dev/null.
CommandResult RunCommand(const std::string& command);

std::string ReadText(const std::string& path);
void WriteText(const std::string& path, const std::string& text);
// The lines of `text` (its newline characters): a one-line error is 1.
int LineCount(const std::string& text);

// The value of a top-level string/number field in a flat JSON object (tests only).
std::string JsonField(const std::string& json, const std::string& key);

}  // namespace lamas::testing
