// File: claims.hpp
// The verdicts of the reproduction report: for each experiment and game, the
// paper's claim split into checks, each with our measured numbers and HOLDS /
// PARTLY / DOES NOT HOLD.
//
// "A beats B" is judged on two metrics, both over the R runs of each curve:
//   1. late reward: agent 1's mean reward per episode over the last 20% of
//      episodes (where the paper's reward curves end), and
//   2. Nash-path rate: the fraction of runs whose final greedy policy follows a
//      Nash path from (0 2).
// A metric counts only when the difference exceeds 1.96 standard errors
// (stats.hpp). Better on both: HOLDS; on one: PARTLY; on neither: DOES NOT HOLD.
// Collisions (Experiments 5-6) are judged on the mean per episode over all
// episodes and over the last 20%.
//
// Example:
//   BeatResult r = Beats(results.curve(proposed_key), results.curve(entropy_key));
//   if (r.verdict == Verdict::kHolds) ...
#pragma once

#include <string>
#include <vector>

#include "common/experiments/reproduce/executor.hpp"
#include "common/experiments/reproduce/stats.hpp"

namespace lamas {

enum class Verdict { kHolds, kPartly, kDoesNotHold };
const char* VerdictText(Verdict verdict);  // "HOLDS", "PARTLY", "DOES NOT HOLD"
// All HOLDS: HOLDS; all DOES NOT HOLD: DOES NOT HOLD; otherwise PARTLY.
Verdict Combine(const std::vector<Verdict>& verdicts);

struct BeatResult {
  Comparison late_reward;
  Comparison nash_rate;
  Verdict verdict = Verdict::kDoesNotHold;
};
BeatResult Beats(const CurveResult& a, const CurveResult& b);

struct ClaimCheck {
  std::string statement;  // "entropy only beats basic"
  std::string measured;   // the numbers behind the verdict
  Verdict verdict = Verdict::kDoesNotHold;
};

struct Judgement {
  std::vector<ClaimCheck> checks;
  Verdict verdict = Verdict::kDoesNotHold;
};

Judgement JudgeFigure(const FigureData& figure, const Results& results);

// "late reward 80.2 [63.1, 97.3], Nash path 18/20, median 34 episodes to Nash".
std::string DescribeCurve(const CurveResult& curve);

// Episodes to a Nash path (kept), over the runs that got there.
struct Speed {
  int runs = 0;
  int reached = 0;
  double median = 0, p10 = 0, p90 = 0;
};
Speed SpeedOf(const CurveResult& curve);

}  // namespace lamas
