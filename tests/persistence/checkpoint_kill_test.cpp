// The atomicity claim of design section 4 with real SIGKILLs: a child process
// writes checkpoints in a loop and is killed at deterministic pseudo-random
// moments; after every kill a good checkpoint is loadable and no step is lost
// that had been completely written before.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "common/games/grid_game.hpp"
#include "common/persistence/checkpoint.hpp"
#include "tests/persistence/checkpoint_testing.hpp"

namespace lamas {
namespace {

using testing::LearnedTable;
using testing::SampleCheckpoint;
using testing::ScratchDir;

constexpr int kKills = 20;
constexpr std::uint64_t kMaxDelayMicros = 30000;

// Large enough (8x8, 2 agents: 8k automata, ~250 kB) that a kill often lands mid-write.
constexpr char kLayout[] =
    "A . . . . . . b\n. . . . . . . .\n. . . . . . . .\n. . . . . . . .\n"
    ". . . . . . . .\n. . . . . . . .\n. . . . . . . .\nB . . . . . . a\n";

// Kills and reaps the child on every way out of the test.
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0) kill_and_wait();
  }
  int kill_and_wait() {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_;
};

// The child: resume after the newest loadable step, signal after the first
// complete write, then write forever.
[[noreturn]] void WriteForever(const std::string& path, const ProbabilityTable& table,
                               const std::string& hash, std::uint64_t from, int ready_fd) {
  try {
    CheckpointWriter writer(path);
    for (std::uint64_t step = from;; ++step) {
      writer.write(SampleCheckpoint(table, hash, step));
      if (step == from && ::write(ready_fd, "x", 1) != 1) ::_exit(3);
    }
  } catch (...) {
    ::_exit(4);
  }
}

TEST(CheckpointKill, AGoodCheckpointSurvivesEverySigkill) {
  const GridGame game(ParseGridLayout(kLayout));
  const ProbabilityTable table = LearnedTable(game, /*updates=*/5000, /*seed=*/3);
  const std::string hash = "kill-test";
  const auto validate = [&](const proto::StoreCheckpoint& c) {
    return ValidateAgainst(c, table, hash);
  };
  ScratchDir dir("ckpt-kill");
  const std::string path = dir.file("store.ckpt");
  WriteCheckpointAtomically(path, SampleCheckpoint(table, hash, 0));

  const CounterRng rng(/*seed=*/2024, /*run=*/0);
  std::uint64_t last = 0;
  int mid_write = 0;
  for (int k = 0; k < kKills; ++k) {
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(ready[0]);
      WriteForever(path, table, hash, last + 1, ready[1]);
    }
    ::close(ready[1]);
    Child child(pid);
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1) << "the child died before its first write";
    ::close(ready[0]);
    std::this_thread::sleep_for(
        std::chrono::microseconds(rng.below(kMaxDelayMicros, k, Stream::kBaseline, 0, 0)));
    const int status = child.kill_and_wait();
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;

    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) ++mid_write;
    }
    std::string why;
    const auto loaded = LoadLatestCheckpoint(path, &why, validate);
    ASSERT_TRUE(loaded.has_value()) << "kill " << k << ": " << why;
    ASSERT_GT(loaded->step(), last) << "kill " << k << ": a completed write was lost";
    last = loaded->step();
  }
  ::testing::Test::RecordProperty("kills_that_left_a_temporary", mid_write);
  ::testing::Test::RecordProperty("checkpoints_written", static_cast<int>(last));
  std::printf("%d kills, %d left a half-written temporary, %llu checkpoints written\n", kKills,
              mid_write, static_cast<unsigned long long>(last));
}

}  // namespace
}  // namespace lamas
