#include "common/automata/probability_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/automata/entropy.hpp"
#include "common/core/error.hpp"

namespace lamas {
namespace {

// Three states: 0 (agent 0 has 2 actions, agent 1 has 3), 1 terminal, 2 (1 and 4).
class ThreeStateGame : public MarkovGame {
 public:
  std::string name() const override { return "three"; }
  int num_agents() const override { return 2; }
  int num_states() const override { return 3; }
  StateId start_state() const override { return 0; }
  bool is_terminal(StateId s) const override { return s == 1; }
  int num_actions(StateId s, int agent) const override {
    if (s == 1) return 0;
    return s == 0 ? (agent == 0 ? 2 : 3) : (agent == 0 ? 1 : 4);
  }
  std::string action_name(StateId, int, int a) const override { return std::to_string(a); }
  std::string state_name(StateId s) const override { return std::to_string(s); }
  RewardBounds reward_bounds(int) const override { return {0.0, 1.0}; }
  void outcomes(StateId, std::span<const int>, std::vector<Outcome>& out) const override {
    out.assign(1, Outcome{1.0, 1, {}, 0, false});
  }
};

TEST(ProbabilityTable, AutomataAreNumberedByStateThenAgentAndStartUniform) {
  const ThreeStateGame game;
  const ProbabilityTable table(game);
  ASSERT_EQ(table.num_automata(), 4);
  EXPECT_EQ(table.automaton(0, 0), 0);
  EXPECT_EQ(table.automaton(0, 1), 1);
  EXPECT_EQ(table.automaton(1, 0), kNoAutomaton);
  EXPECT_EQ(table.automaton(2, 1), 3);
  EXPECT_EQ(table.state_of(3), 2);
  EXPECT_EQ(table.agent_of(3), 1);
  EXPECT_EQ(table.num_probabilities(), 2u + 3u + 1u + 4u);
  EXPECT_DOUBLE_EQ(table.probabilities(1)[2], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(table.entropy(3), 2.0);
  EXPECT_DOUBLE_EQ(table.entropy(2), 0.0);
}

TEST(ProbabilityTable, EntropyCacheFollowsEveryUpdate) {
  const ThreeStateGame game;
  ProbabilityTable table(game);
  const LinearScheme scheme = LinearScheme::RewardInaction(0.3);
  for (int t = 0; t < 50; ++t) table.update(3, t % 4, 0.1 * (t % 10), scheme);
  EXPECT_NEAR(table.entropy(3), EntropyBits(table.probabilities(3)), 1e-15);
  const double mean = (EntropyBits(table.probabilities(0)) + EntropyBits(table.probabilities(1)) +
                       EntropyBits(table.probabilities(2)) + EntropyBits(table.probabilities(3))) / 4;
  EXPECT_NEAR(table.mean_entropy(), mean, 1e-12);
}

// update_lazy and assign leave an entropy stale; entropy(), mean_entropy() and
// refresh_entropies() recompute it: always the very double of the values.
TEST(ProbabilityTable, AnEntropyLeftStaleByALazyUpdateOrAnAssignIsRecomputedWhenRead) {
  const ThreeStateGame game;
  ProbabilityTable table(game);
  const LinearScheme scheme = LinearScheme::RewardInaction(0.3);
  const auto expect_fresh = [&table](const char* after) {
    double sum = 0.0;
    for (AutomatonId id = 0; id < table.num_automata(); ++id) {
      ASSERT_EQ(table.entropy(id), EntropyBits(table.probabilities(id)))
          << after << ", automaton " << id;
      sum += table.entropy(id);
    }
    ASSERT_EQ(table.mean_entropy(), sum / table.num_automata()) << after;
  };
  for (int t = 0; t < 40; ++t) {
    table.update_lazy(t % table.num_automata(), 0, 0.1 * (t % 10), scheme);
    if (t % 3 == 0) expect_fresh("a lazy update");
  }
  const double before = table.entropy(3);
  table.assign(3, std::vector<double>{0.5, 0.5, 0.0, 0.0});
  EXPECT_EQ(table.entropy(3), 1.0);
  EXPECT_NE(table.entropy(3), before);
  table.update_lazy(0, 1, 0.0, scheme);
  table.assign(1,
               std::vector<double>(table.probabilities(1).begin(), table.probabilities(1).end()));
  table.refresh_entropies();
  expect_fresh("refresh_entropies");
}

TEST(ProbabilityTable, HashCoversEveryProbabilityInOrder) {
  const ThreeStateGame game;
  ProbabilityTable a(game);
  ProbabilityTable b(game);
  EXPECT_EQ(a.sha256(), b.sha256());
  Sha256 manual;
  manual.update_doubles(a.values());
  EXPECT_EQ(a.sha256(), manual.hex_digest());
  b.update(0, 1, 0.0, LinearScheme::RewardInaction(0.1));
  EXPECT_NE(a.sha256(), b.sha256());
}

TEST(ProbabilityTable, AssignRejectsNonProbabilityVectors) {
  const ThreeStateGame game;
  ProbabilityTable table(game);
  const std::vector<double> bad = {0.7, 0.7};
  EXPECT_THROW(table.assign(0, bad), ContractViolation);
  const std::vector<double> good = {0.25, 0.75};
  table.assign(0, good);
  EXPECT_DOUBLE_EQ(table.probabilities(0)[1], 0.75);
}

}  // namespace
}  // namespace lamas
