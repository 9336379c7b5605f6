// The human summary of `lamas launch` (services/lamas/launch_summary.hpp),
// from a summary.json written here: the lines a user reads to see whether
// the async walkers kept up.
#include "services/lamas/launch_summary.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/games/registry.hpp"

namespace lamas {
namespace {

// An async run's summary.json, with the store's applied updates and the
// walker waits that ran out.
std::string AsyncSummary(double applied, double waits_ran_out) {
  return R"({"game": "gg1", "runs": 1, "la_updates": 1000000, "table_sha256": "ab",
             "dds": {"mode": "async", "steps_per_second": 900, "walkers_max": 2,
                     "store_applied": )" +
         std::to_string(applied) + R"(, "store_walker_wait_timeouts": )" +
         std::to_string(waits_ran_out) + "}, \"processes\": {}}";
}

std::string AppliedLine(const std::string& summary) {
  TrainRequest request;
  request.game = LoadGame("gg1");
  LaunchSummaryInput in;
  in.request = &request;
  in.walkers_asked = 2;
  in.summary_json = summary;
  const std::string text = LaunchHumanSummary(in);
  const auto at = text.find("\napplied ");
  if (at == std::string::npos) return "(no applied line in:\n" + text + ")";
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

TEST(LaunchSummary, AnAsyncRunWhoseWalkerWaitsRanOutSaysHowManyOnItsAppliedLine) {
  EXPECT_EQ(
      AppliedLine(AsyncSummary(1e6, 12)),
      "applied      1 M of the 1 M updates the steps call for (100%); 12 agent updates waited "
      "the whole 250 ms for the walkers (see the store's log)");
  EXPECT_EQ(AppliedLine(AsyncSummary(1e6, 1)),
            "applied      1 M of the 1 M updates the steps call for (100%); 1 agent update waited "
            "the whole 250 ms for the walkers (see the store's log)");
}

TEST(LaunchSummary, AnAsyncRunWithoutWaitsThatRanOutSaysOnlyWhatWasApplied) {
  EXPECT_EQ(
      AppliedLine(AsyncSummary(0.5e6, 0)),
      "applied      0.5 M of the 1 M updates the steps call for (50%): the walkers did not keep "
      "up with the steps");
}

}  // namespace
}  // namespace lamas
