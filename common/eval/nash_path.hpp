// File: nash_path.hpp
// "Reached a Nash path" (Tables 1-2 of the seed paper; Hu & Wellman's criterion,
// reference notes section 6.5), judged at the policy level from the start state:
// * GG1-like grid games (deterministic): following the joint policy every agent
//   reaches its own goal in its shortest-path number of steps, with no collision.
// * GG2 (barrier): in the branch where every barrier crossing succeeds, both agents
//   reach the goal in their shortest number of steps without colliding, and exactly
//   one of them avoids every barrier cell (the centre path) while the other
//   crosses a barrier.
// * Any other game: the joint policy is a pure Nash equilibrium from the start
//   state, i.e. NashConv <= 1e-9.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/core/markov_game.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

class GridGame;

bool FollowsNashPath(const MarkovGame& game, const JointPolicy& policy);

// What a judge reads of a policy it need not build: the action of `agent` in
// non-terminal state `s`.
using PolicyLookup = std::function<int(StateId s, int agent)>;

// FollowsNashPath for a sequence of policies (one per episode) that rarely
// changes where it matters: the last verdict is kept and a policy is judged
// again only when it differs from the last one judged in a state that
// judgment read. On a grid game those are the states its roll-out visited
// (the verdict is a function of the policy there: the roll-out is
// deterministic and reads no other state, nor does the rest of the test);
// on any other game, every state. So every verdict equals FollowsNashPath's.
//
//   NashPathJudge judge(game);
//   for (...) nash.push_back(judge.follows(learner.greedy_policy()));
//   // or, building the policy only when it is judged again:
//   for (...) nash.push_back(judge.follows_greedy(learner));
class NashPathJudge {
 public:
  explicit NashPathJudge(const MarkovGame& game);
  bool follows(const JointPolicy& policy);
  bool follows(const PolicyLookup& lookup, const std::function<JointPolicy()>& build);
  // follows on the greedy policy of `learner` (its greedy_action(s, agent)
  // and greedy_policy(), as a Learner has them).
  template <class GreedySource>
  bool follows_greedy(const GreedySource& learner) {
    return follows([&learner](StateId s, int agent) { return learner.greedy_action(s, agent); },
                   [&learner] { return learner.greedy_policy(); });
  }
  int judged() const { return judged_; }  // how many policies FollowsNashPath saw

 private:
  bool unchanged(const PolicyLookup& lookup) const;  // at every state the last judgment read
  bool judge(const JointPolicy& policy);

  const MarkovGame* game_;
  const GridGame* grid_;  // null: not a grid game
  JointPolicy last_;
  std::vector<StateId> read_;  // grid games: the states the last roll-out visited
  bool verdict_ = false;
  int judged_ = 0;
};

// The cells each agent visits from the start under the policy (grid games; the
// barrier-success branch), for drawing the path on the board.
std::vector<std::vector<int>> PolicyPaths(const MarkovGame& game, const JointPolicy& policy,
                                          int max_steps = 100);

// An ASCII board with each agent's path drawn (digits = agent number, in step
// order), for reports; a one-line-per-state listing for non-grid games.
std::string RenderPolicy(const MarkovGame& game, const JointPolicy& policy);
// What RenderPolicy's symbols mean ("" where it draws no board).
std::string RenderPolicyLegend(const MarkovGame& game);

}  // namespace lamas
