#include "common/core/thread_team.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>
#include <vector>

namespace lamas {
namespace {

TEST(ThreadTeam, EveryMemberRunsEachTaskOnceAndItsWritesAreSeenWhenRunReturns) {
  for (int size : {1, 2, 3, 5}) {
    ThreadTeam team(size);
    ASSERT_EQ(team.size(), size);
    std::vector<long long> per_member(size, 0);
    std::vector<long long> input(1000);
    for (int task = 0; task < 2000; ++task) {
      std::iota(input.begin(), input.end(), task);  // written by the caller before run()
      team.run([&](int member) {
        const std::size_t begin = input.size() * member / size;
        const std::size_t end = input.size() * (member + 1) / size;
        for (std::size_t i = begin; i < end; ++i) per_member[member] += input[i];
      });
    }
    long long total = 0;
    for (long long v : per_member) total += v;
    long long expected = 0;
    for (int task = 0; task < 2000; ++task) expected += 1000LL * task + 999LL * 1000 / 2;
    EXPECT_EQ(total, expected) << "size " << size;
  }
}

TEST(ThreadTeam, MemberZeroIsTheCallingThread) {
  ThreadTeam team(3);
  std::vector<std::thread::id> ids(3);
  team.run([&](int member) { ids[member] = std::this_thread::get_id(); });
  EXPECT_EQ(ids[0], std::this_thread::get_id());
  EXPECT_NE(ids[1], ids[0]);
  EXPECT_NE(ids[2], ids[0]);
  EXPECT_NE(ids[1], ids[2]);
}

TEST(ThreadTeam, RunRethrowsTheLowestThrowingMembersExceptionAfterAllReturnedAndTheTeamStaysUsable) {
  ThreadTeam team(3);
  std::vector<int> done(3, 0);
  try {
    team.run([&](int member) {
      done[member] = 1;
      if (member >= 1) throw std::runtime_error("member " + std::to_string(member));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "member 1");
  }
  EXPECT_EQ(done, (std::vector<int>{1, 1, 1}));
  int calls = 0;
  std::vector<int> ran(3, 0);
  team.run([&](int member) { ran[member] = 1; });
  for (int r : ran) calls += r;
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace lamas
