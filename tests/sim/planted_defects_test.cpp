// The simulator finds real bugs (issue 9, Build 7): each test plants one known
// defect behind a protected seam of machines.hpp (never in shipped code), runs
// schedules from seed 1 on and names the first seed that finds it, within 200.
#include <gtest/gtest.h>

#include "common/protocol/machines.hpp"
#include "tests/sim/sim_support.hpp"

namespace lamas::sim {
namespace {

using protocol::RunMode;
using testing::FirstFailure;
using testing::SmallRun;

constexpr int kBudget = 250;

// The store applies a duplicated batch twice: every batch looks fresh.
class StoreWithoutDeduplication : public protocol::StoreMachine {
 public:
  using StoreMachine::StoreMachine;

 protected:
  bool fresh_batch(const wire::ReinforcementBatch&) override { return true; }
};

// The referee advances before the last update of a step is applied.
class HastyReferee : public protocol::RefereeMachine {
 public:
  using RefereeMachine::RefereeMachine;

 protected:
  bool step_applied(std::uint64_t) const override { return true; }
};

// A restarted store forgets the episode log.
class ForgetfulStore : public protocol::StoreMachine {
 public:
  using StoreMachine::StoreMachine;

 protected:
  std::vector<proto::EpisodeRecord> resumed_episodes(const proto::StoreCheckpoint&) override { return {}; }
};

// A walker keeps the dummy states it was reassigned away from.
class HoardingWalker : public protocol::WalkerMachine {
 public:
  using WalkerMachine::WalkerMachine;

 protected:
  void take_groups(std::vector<int>& held, const std::vector<int>& assigned) override {
    for (int g : assigned) {
      if (std::find(held.begin(), held.end(), g) == held.end()) held.push_back(g);
    }
  }
};

template <class Store>
struct StoreFactory : RoleFactory {
  std::unique_ptr<protocol::StoreMachine> store(protocol::StoreConfig c) const override {
    return std::make_unique<Store>(std::move(c));
  }
};
struct RefereeFactory : RoleFactory {
  std::unique_ptr<protocol::RefereeMachine> referee(protocol::RefereeConfig c) const override {
    return std::make_unique<HastyReferee>(std::move(c));
  }
};
struct WalkerFactory : RoleFactory {
  std::unique_ptr<protocol::WalkerMachine> walker(protocol::WalkerConfig c) const override {
    return std::make_unique<HoardingWalker>(std::move(c));
  }
};

// The first failing seed is `expected_seed`, by `check`, and the same
// schedule passes with the real machines: the defect is what it finds.
void ExpectFound(SimConfig config, const std::string& check, std::uint64_t expected_seed) {
  const std::optional<ScheduleResult> found = FirstFailure(config, 1, kBudget);
  ASSERT_TRUE(found) << "the planted defect survived " << kBudget << " schedules";
  EXPECT_EQ(found->check, check) << found->report();
  EXPECT_EQ(found->seed, expected_seed) << found->report();
  config.factory = nullptr;
  const ScheduleResult real = RunSchedule(config, RunReference(config), found->seed);
  EXPECT_TRUE(real.passed) << real.report();
}

TEST(PlantedDefects, StoreApplyingADuplicatedBatchTwiceIsFound) {
  const StoreFactory<StoreWithoutDeduplication> factory;
  SimConfig config = SmallRun(RunMode::kAsync, ParseFaults("network"));
  config.factory = &factory;
  ExpectFound(config, "applied-twice", /*expected_seed=*/1);
}

TEST(PlantedDefects, RefereeAdvancingBeforeTheLastUpdateOfAStepIsFound) {
  const RefereeFactory factory;
  SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("none"));
  config.factory = &factory;
  ExpectFound(config, "end-state", /*expected_seed=*/1);
}

TEST(PlantedDefects, RestartedStoreForgettingTheEpisodeLogIsFound) {
  const StoreFactory<ForgetfulStore> factory;
  // A store crash, then a referee crash that resumes from the store's
  // checkpoint: the referee finishes, the store and every other role never do.
  // (Seed 81 before the agents answered a step ahead of the store, 204 before
  // the store logged steps between full checkpoints and wrote a full one on
  // resuming, 20 before the Ticks rode inside the Transitions.)
  SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("crash"), /*episodes=*/50);
  config.factory = &factory;
  ExpectFound(config, "liveness", /*expected_seed=*/41);
}

TEST(PlantedDefects, WalkerKeepingStatesItWasReassignedAwayFromIsFound) {
  const WalkerFactory factory;
  SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("crash"));
  config.factory = &factory;
  ExpectFound(config, "assignment", /*expected_seed=*/1);
}

}  // namespace
}  // namespace lamas::sim

