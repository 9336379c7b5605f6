#include "tests/recovery/recovery_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/persistence/checkpoint.hpp"
#include "tests/dds/support.hpp"

namespace lamas::testing {

RunUnderTest::RunUnderTest() { std::filesystem::create_directories(out()); }

RunUnderTest::~RunUnderTest() {
  // A launch forwards the stop to its own children; the shm files of anything
  // killed hard are removed after.
  group.stop_all(std::chrono::seconds(10));
  net::CleanZombieShm();
}

std::string RunUnderTest::domain() const { return std::to_string(dds::testing::ProcessDomain()); }

std::vector<std::string> RunFlags(int episodes) {
  return {"--game", "gg1", "--seed", "3", "--episodes", std::to_string(episodes)};
}

namespace {

// (pid, executable name) of every child of `parent`.
std::vector<std::pair<pid_t, std::string>> ChildrenOf(pid_t parent) {
  namespace fs = std::filesystem;
  std::vector<std::pair<pid_t, std::string>> children;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = -1;
    rest >> state >> ppid;
    if (ppid != parent) continue;
    std::error_code ignored;
    const fs::path exe = fs::read_symlink(entry.path() / "exe", ignored);
    children.emplace_back(static_cast<pid_t>(std::stoi(name)), exe.filename().string());
  }
  return children;
}

}  // namespace

pid_t ChildOf(pid_t parent, const std::string& program) {
  for (const auto& [pid, exe] : ChildrenOf(parent)) {
    if (exe == program) return pid;
  }
  return -1;
}

pid_t ChildOfWithArg(pid_t parent, const std::string& program, const std::string& arg) {
  for (const auto& [pid, exe] : ChildrenOf(parent)) {
    if (exe != program) continue;
    std::ifstream cmdline("/proc/" + std::to_string(pid) + "/cmdline");
    std::string word;
    while (std::getline(cmdline, word, '\0')) {
      if (word == arg) return pid;
    }
  }
  return -1;
}

std::string ChildStacks(pid_t parent) {
  if (!std::filesystem::exists("/usr/bin/gdb")) return "";
  std::string text;
  for (const auto& [pid, exe] : ChildrenOf(parent)) {
    const CommandResult r =
        RunCommand("/usr/bin/gdb -batch -p " + std::to_string(pid) + " -ex 'thread apply all bt 14' 2>&1");
    text += "\n=== stacks of " + exe + " (pid " + std::to_string(pid) + ")\n" + r.out;
  }
  return text;
}

bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::optional<proto::StoreCheckpoint> ReadCheckpoint(const std::string& path) {
  try {
    return LoadLatestCheckpoint(path, nullptr);
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable for a moment (e.g. permissions); try again later
  }
}

std::int64_t CheckpointVersion(const std::string& path) {
  const std::optional<proto::StoreCheckpoint> c = ReadCheckpoint(path);
  return c ? static_cast<std::int64_t>(c->version()) : -1;
}

std::string UninterruptedTableSha(int episodes, const std::string& out) {
  std::string command = kLamas + " train --runs 1 --json";
  for (const std::string& flag : RunFlags(episodes)) command += " " + flag;
  if (!out.empty()) command += " --out " + out;
  return JsonField(RunCommand(command).out, "table_sha256");
}

std::string EpisodeMetrics(const std::string& csv_path) {
  std::istringstream in(ReadText(csv_path));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

int Occurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

}  // namespace lamas::testing
