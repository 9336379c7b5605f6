// Bad input on the wire (issue 5, design section 4): while an honest lockstep
// run goes on, lamas-hostile sends the store every kind of bad batch at the
// highest rate the reliable topic takes. The store must reject and count each
// kind in StoreStats, every table it publishes must keep its invariants, and
// the honest run must end with the in-process table.
#include <gtest/gtest.h>

#include <chrono>

#include "tests/dds/support.hpp"
#include "tests/net/net_support.hpp"
#include "tests/wire/bad_batches.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;

std::int64_t Count(const std::string& json, const std::string& key) {
  const std::string value = JsonField(json, key);
  return value.empty() ? -1 : std::stoll(value);
}

TEST(WireBadInput, StoreRejectsEveryKindKeepsItsInvariantsAndTheHonestRunItsTable) {
  const std::string flags = QuickRunFlags(/*episodes=*/20, /*seed=*/21);
  const std::string train = TrainSummary(flags);
  // The hostile participant waits for the run's GameSpec, so it attacks from step 0.
  lamas::dds::testing::ChildProcess hostile(
      Bin("lamas-hostile"), {"--domain", std::to_string(Domain()), "--attack", "bad-input", "--seconds", "150"});
  const auto launch = Launch(flags + " --mode lockstep --walkers 2");
  std::string report = hostile.read_line(std::chrono::seconds(30));
  while (!report.empty() && report.front() != '{') report = hostile.read_line(std::chrono::seconds(30));  // Fast DDS logs to stdout
  EXPECT_EQ(hostile.wait(), 0);
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  ASSERT_FALSE(report.empty());
  SCOPED_TRACE(report);

  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train, "table_sha256"));
  EXPECT_EQ(JsonField(launch.out, "la_updates"), JsonField(train, "la_updates"));
  EXPECT_EQ(JsonField(report, "final_report_seen"), "true");
  EXPECT_GT(Count(report, "shards_received"), 0);
  EXPECT_EQ(Count(report, "invariant_violations"), 0) << JsonField(report, "first_violation");
  // Every kind reached the store and was counted under its own counter; the
  // store counts nothing the hostile did not send (honest input is never rejected).
  for (int k = 0; k < kBadKindCount; ++k) {
    const std::string counter = CounterName(static_cast<BadKind>(k));
    SCOPED_TRACE(counter);
    EXPECT_GT(Count(report, "sent_" + KindName(static_cast<BadKind>(k))), 0);
    EXPECT_GT(Count(report, "store_" + counter), 0);
    EXPECT_LE(Count(report, "store_" + counter), Count(report, "expected_" + counter));
  }
  EXPECT_GT(Count(launch.out, "store_rejected"), 0);
}

}  // namespace
}  // namespace lamas::net::testing
