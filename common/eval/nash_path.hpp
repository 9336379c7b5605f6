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

#include <string>
#include <vector>

#include "common/core/markov_game.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

bool FollowsNashPath(const MarkovGame& game, const JointPolicy& policy);

// FollowsNashPath for a sequence of policies (one per episode) that rarely
// changes: the last verdict is kept and the policy is judged again only when it
// differs from the last one judged. FollowsNashPath is a pure function of
// (game, policy), so every verdict equals FollowsNashPath's.
//
//   NashPathJudge judge(game);
//   for (...) nash.push_back(judge.follows(learner.greedy_policy()));
class NashPathJudge {
 public:
  explicit NashPathJudge(const MarkovGame& game) : game_(&game) {}
  bool follows(const JointPolicy& policy);
  int judged() const { return judged_; }  // how many policies FollowsNashPath saw

 private:
  const MarkovGame* game_;
  JointPolicy last_;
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
