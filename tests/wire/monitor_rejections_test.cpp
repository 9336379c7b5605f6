// `lamas monitor` shows the store's rejections by kind (issue 5): the view
// renders every non-zero StoreStats counter under its name, and the total.
#include <gtest/gtest.h>

#include "common/net/monitor_view.hpp"
#include "common/protocol/store_core.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

TEST(MonitorRejections, ViewListsEachRejectedKindWithItsCountAndTheTotal) {
  StoreCounters counters;
  counters.applied = 40;
  counters.unknown_automaton = 3;
  counters.non_finite_beta = 5;
  counters.empty_batch = 2;
  counters.oversized_batch = 1;
  RunSpec spec;
  spec.run_id = 9;
  MonitorView view;
  view.on_stats(ToStoreStats(spec, 0, counters, /*version=*/1, /*updates_per_second=*/0));
  const std::string text = view.render(/*now_s=*/0);
  EXPECT_NE(text.find("40 applied, 11 rejected"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown_automaton 3, non_finite_beta 5, empty_batch 2, oversized_batch 1"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("wrong_run"), std::string::npos) << text;  // zero counters stay out of the way
}

TEST(MonitorRejections, StoreStatsCarriesEveryCounterTheStoreKeeps) {
  StoreCounters counters;
  counters.unknown_automaton = 1;
  counters.action_out_of_range = 2;
  counters.non_finite_beta = 3;
  counters.beta_out_of_range = 4;
  counters.wrong_run = 5;
  counters.wrong_game = 6;
  counters.malformed_batch = 7;
  counters.empty_batch = 8;
  counters.oversized_batch = 9;
  counters.wrong_partition = 10;
  counters.not_owned = 11;
  const wire::StoreStats stats = ToStoreStats(RunSpec{}, 0, counters, 0, 0);
  EXPECT_EQ(RejectedTotal(stats), counters.rejected());
  std::uint64_t expected = 1;
  for (const auto& [kind, count] : RejectedByKind(stats)) EXPECT_EQ(count, expected++) << kind;
}

}  // namespace
}  // namespace lamas::net::testing
