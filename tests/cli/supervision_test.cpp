// The supervisor of `lamas launch` restarts a role that failed at run time
// (exit 3, or any code but 2) or died by a signal, never one that refused its
// configuration (exit 2), and gives up after --max-restarts.
#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "services/lamas/launch_command.hpp"

namespace lamas {
namespace {

net::ChildExit Exit(int code, bool signaled = false) {
  net::ChildExit e;
  e.name = "store";
  e.code = code;
  e.signaled = signaled;
  return e;
}

TEST(Supervision, ARuntimeFailureIsRestartedUntilTheRestartsAreUsedUp) {
  EXPECT_EQ(DecideChildFate(Exit(kRuntimeFailureExitCode), 0, 3), ChildFate::kRestart);
  EXPECT_EQ(DecideChildFate(Exit(kRuntimeFailureExitCode), 2, 3), ChildFate::kRestart);
  EXPECT_EQ(DecideChildFate(Exit(kRuntimeFailureExitCode), 3, 3), ChildFate::kFailed);
}

TEST(Supervision, ARoleKilledBySignalIsRestarted) {
  EXPECT_EQ(DecideChildFate(Exit(128 + 9, /*signaled=*/true), 0, 3), ChildFate::kRestart);
  // 128 + 2 looks like exit 2's neighbour but is SIGINT: restarted too.
  EXPECT_EQ(DecideChildFate(Exit(128 + 2, /*signaled=*/true), 0, 1), ChildFate::kRestart);
}

TEST(Supervision, ARefusalIsNeverRestarted) {
  EXPECT_EQ(DecideChildFate(Exit(kUsageExitCode), 0, 3), ChildFate::kRefused);
  EXPECT_EQ(DecideChildFate(Exit(kUsageExitCode), 0, 100), ChildFate::kRefused);
}

TEST(Supervision, ACleanExitIsDone) { EXPECT_EQ(DecideChildFate(Exit(0), 0, 3), ChildFate::kDone); }

}  // namespace
}  // namespace lamas
