// The opt-in hop trace (common/net/hop_trace.hpp): off without LAMAS_HOP_TRACE,
// and with it one line per event, in order, with the topic and step.
#include "common/net/hop_trace.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/command_runner.hpp"

namespace lamas::net {
namespace {

std::string TraceFile(const std::string& dir) { return dir + "/" + std::to_string(::getpid()) + ".tsv"; }

TEST(HopTrace, WritesOneLinePerEventWithItsTopicAndStepWhenEnabled) {
  testing::TempDir dir;
  ::setenv("LAMAS_HOP_TRACE", dir.path().c_str(), 1);
  {
    HopTrace trace = HopTrace::FromEnvironment("referee");
    ::unsetenv("LAMAS_HOP_TRACE");
    ASSERT_TRUE(trace.enabled());
    wire::Tick tick;
    tick.step(7);
    trace.mark(HopTrace::Event::kWake);
    trace.note(HopTrace::Event::kSend, protocol::Payload(tick));
    trace.note(HopTrace::Event::kArrive, protocol::Payload(tick), /*at=*/HopTrace::Now());
  }
  std::istringstream lines(testing::ReadText(TraceFile(dir.path())));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "# referee");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::vector<std::string> row;
    for (std::string f; std::getline(fields, f, '\t');) row.push_back(f);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{rows[0][0], "wake", "-", "0"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{rows[1][0], "send", "tick", "7"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{rows[2][0], "arrive", "tick", "7"}));
  EXPECT_LE(std::stoll(rows[0][0]), std::stoll(rows[1][0]));
  EXPECT_LE(std::stoll(rows[1][0]), std::stoll(rows[2][0]));
}

TEST(HopTrace, IsOffAndWritesNothingWithoutTheVariable) {
  testing::TempDir dir;
  ::unsetenv("LAMAS_HOP_TRACE");
  {
    HopTrace trace = HopTrace::FromEnvironment("store");
    EXPECT_FALSE(trace.enabled());
    trace.mark(HopTrace::Event::kWake);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  EXPECT_FALSE(std::filesystem::exists(TraceFile(dir.path())));
}

}  // namespace
}  // namespace lamas::net
