// WaitSetLoop wakes for data on the right reader, on timeout, and at once on
// stop(); SignalStop turns SIGTERM into that stop().
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <future>
#include <thread>

#include "common/dds/signal_stop.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

using namespace std::chrono_literals;

struct TickPair {
  Participant participant{testing::ProcessDomain()};
  Topic<wire::Tick> ticks{participant};
  Topic<wire::Transition> transitions{participant};
  Writer<wire::Tick> tick_writer{ticks};
  Reader<wire::Tick> tick_reader{ticks};
  Reader<wire::Transition> transition_reader{transitions};
};

TEST(WaitSetLoop, StopWakesAWaitBlockedInAnotherThread) {
  WaitSetLoop loop;
  auto waiting = std::async(std::launch::async, [&] { return loop.wait(600s); });
  std::this_thread::sleep_for(50ms);  // let it block (the result holds either way)
  loop.stop();
  // A broken stop() makes this wait the full 600 s and then report not stopped.
  EXPECT_TRUE(waiting.get().stopped);
}

TEST(WaitSetLoop, EveryWaitAfterStopReturnsStopped) {
  WaitSetLoop loop;
  loop.stop();
  EXPECT_TRUE(loop.wait(600s).stopped);
  EXPECT_TRUE(loop.wait(600s).stopped);
}

TEST(WaitSetLoop, ATimeoutReturnsNoReaderAndNotStopped) {
  TickPair pair;
  WaitSetLoop loop;
  loop.attach(pair.tick_reader);
  const ReadySet ready = loop.wait(20ms);
  EXPECT_FALSE(ready.stopped);
  EXPECT_TRUE(ready.empty());
}

TEST(WaitSetLoop, ReportsOnlyTheReaderThatHasData) {
  TickPair pair;
  WaitSetLoop loop;
  loop.attach(pair.tick_reader);
  loop.attach(pair.transition_reader);
  ASSERT_TRUE(pair.tick_writer.wait_for_readers(1, testing::kDeadline));
  wire::Tick tick;
  tick.step(5);
  ASSERT_TRUE(pair.tick_writer.write(tick));

  const ReadySet ready = loop.wait(testing::kDeadline);
  EXPECT_TRUE(ready.contains(pair.tick_reader));
  EXPECT_FALSE(ready.contains(pair.transition_reader));
  const auto got = pair.tick_reader.take();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].step(), 5u);
}

TEST(WaitSetLoop, AReaderDestroyedWhileAttachedLeavesTheLoopUsable) {
  Participant participant(testing::ProcessDomain());
  Topic<wire::Tick> ticks(participant);
  WaitSetLoop loop;
  {
    Reader<wire::Tick> reader(ticks);
    loop.attach(reader);
  }
  EXPECT_TRUE(loop.wait(10ms).empty());
  loop.stop();
  EXPECT_TRUE(loop.wait(600s).stopped);
}

// Runs in a forked child: the parent test process may hold DDS threads that
// do not block SIGTERM, and one of them would take the signal.
TEST(SignalStop, SigtermRunsTheStopCallbackInsteadOfKillingTheProcess) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    WaitSetLoop loop;
    SignalStop signals([&] { loop.stop(); });
    ::kill(::getpid(), SIGTERM);
    const bool stopped = loop.wait(30s).stopped;
    ::_exit(stopped && signals.received() == SIGTERM ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace lamas::dds
