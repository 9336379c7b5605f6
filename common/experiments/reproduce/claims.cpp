#include "common/experiments/reproduce/claims.hpp"

#include <algorithm>
#include <functional>

#include "common/core/error.hpp"

namespace lamas {
namespace {

using CurveRef = std::pair<std::string, const CurveResult*>;  // label, curve

std::vector<CurveRef> Curves(const FigureData& figure, const Results& results) {
  std::vector<CurveRef> out;
  for (const PlottedSeries& s : figure.series) out.emplace_back(s.series.label, &results.curve(s.key));
  return out;
}

std::string Signed(const Comparison& c, int decimals, double scale = 1.0) {
  std::string text = c.diff >= 0 ? "+" : "";
  text += Fixed(c.diff * scale, decimals);
  text += c.sign > 0 ? " (significant)" : c.sign < 0 ? " (significantly worse)" : " (not significant)";
  return text;
}

std::string BeatText(const BeatResult& r) {
  return "late reward " + Fixed(r.late_reward.a) + " vs " + Fixed(r.late_reward.b) + ", diff " +
         Signed(r.late_reward, 1) + "; Nash path " + Fixed(100 * r.nash_rate.a, 0) + "% vs " +
         Fixed(100 * r.nash_rate.b, 0) + "%, diff " + Signed(r.nash_rate, 0, 100.0) + " points";
}

ClaimCheck BeatCheck(const CurveRef& a, const CurveRef& b) {
  const BeatResult r = Beats(*a.second, *b.second);
  return {a.first + " beats " + b.first, BeatText(r), r.verdict};
}

Verdict FromCount(int good, int total) {
  if (good == total) return Verdict::kHolds;
  return good == 0 ? Verdict::kDoesNotHold : Verdict::kPartly;
}

// One scalar per run, and whether larger is better.
struct RunMetric {
  std::string name;
  std::function<std::vector<double>(const CurveResult&)> values;
  bool larger_is_better = true;
};

std::vector<double> NashIndicators(const CurveResult& c) {
  std::vector<double> v;
  for (const RunRecord& r : c.runs) v.push_back(r.nash_path ? 1.0 : 0.0);
  return v;
}

const RunMetric kLateReward{"late reward", [](const CurveResult& c) { return c.late_rewards(); }, true};
const RunMetric kNashPath{"Nash-path rate", NashIndicators, true};
const RunMetric kCollisions{"collisions per episode (all episodes)",
                            [](const CurveResult& c) { return c.mean_collisions(); }, false};
const RunMetric kLateCollisions{"collisions per episode (last 20%)",
                                [](const CurveResult& c) { return c.late_collisions(); }, false};

// "the claimed curve is the best", per metric: it has the best mean (full credit),
// is behind the best by less than the noise (half: not confirmed, not refuted),
// or is significantly behind (none).
ClaimCheck BestCheck(const std::vector<CurveRef>& curves, std::size_t claimed,
                     const std::vector<RunMetric>& metrics) {
  ClaimCheck check{curves[claimed].first + " is the best", "", Verdict::kDoesNotHold};
  double credit = 0.0;
  for (const RunMetric& m : metrics) {
    std::size_t best = claimed;
    std::vector<double> means;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      means.push_back(MeanWithCi(m.values(*curves[i].second)).mean);
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const bool better = m.larger_is_better ? means[i] > means[best] + 1e-12 : means[i] < means[best] - 1e-12;
      if (better) best = i;
    }
    const Comparison c = CompareMeans(m.values(*curves[claimed].second), m.values(*curves[best].second));
    credit += best == claimed ? 1.0 : c.sign == 0 ? 0.5 : 0.0;
    check.measured += (check.measured.empty() ? "" : "; ") + m.name + ":";
    for (std::size_t i = 0; i < curves.size(); ++i) {
      check.measured += " " + curves[i].first + " " + Fixed(means[i], 2) + (i == best ? " (best)" : "");
    }
    if (best != claimed) {
      check.measured += c.sign == 0 ? ", the claimed one behind within noise" : ", the claimed one significantly behind";
    }
  }
  const double full = static_cast<double>(metrics.size());
  check.verdict = credit >= full ? Verdict::kHolds : credit > 0.0 ? Verdict::kPartly : Verdict::kDoesNotHold;
  return check;
}

double WindowMean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += v[i];
  return sum / static_cast<double>(to - from);
}

// Block means of `size` episodes over [0, end).
std::vector<double> Blocks(const std::vector<double>& v, std::size_t end, std::size_t size) {
  std::vector<double> out;
  for (std::size_t from = 0; from + size <= end; from += size) out.push_back(WindowMean(v, from, from + size));
  return out;
}

// Judged over the learning phase: the episodes until the mean entropy has made 90%
// of its total fall, doubled (the flat converged tail would only add noise).
std::vector<ClaimCheck> EntropyAndReward(const CurveResult& c) {
  const std::vector<double>& h = c.of(Metric::kStartEntropy).mean;
  const std::vector<double>& r = c.of(Metric::kReward1).mean;
  const std::size_t n = h.size();
  const std::size_t early = std::max<std::size_t>(5, n / 50);
  const std::size_t late = n - std::max<std::size_t>(1, static_cast<std::size_t>(n * kLateFraction));
  const double h0 = WindowMean(h, 0, early), h1 = WindowMean(h, late, n);
  const double r0 = WindowMean(r, 0, early), r1 = WindowMean(r, late, n);
  std::size_t phase = 0;
  while (phase < n && h[phase] > h1 + 0.1 * (h0 - h1)) ++phase;
  const std::size_t end = std::min(n, std::max<std::size_t>(50, 2 * phase));
  const std::size_t block = std::max<std::size_t>(1, end / 25);
  const double corr = Correlation(Blocks(h, end, block), Blocks(r, end, block));
  const bool directions = h1 < h0 && r1 > r0;
  const Verdict v = directions && corr <= -0.5 ? Verdict::kHolds
                    : directions || corr <= -0.5 ? Verdict::kPartly
                                                  : Verdict::kDoesNotHold;
  return {{"entropy at (0 2) falls while the reward rises",
           "entropy " + Fixed(h0, 3) + " -> " + Fixed(h1, 3) + " bits and reward " + Fixed(r0) + " -> " +
               Fixed(r1) + " (first " + std::to_string(early) + " episodes -> last 20%); over the learning "
               "phase (episodes 1-" + std::to_string(end) + ", blocks of " + std::to_string(block) +
               ") the mean curves correlate at " + Fixed(corr, 2),
           v}};
}

std::vector<ClaimCheck> GeneralEntropyFalls(const CurveResult& c) {
  const std::vector<double>& h = c.of(Metric::kGeneralEntropy).mean;
  const std::size_t windows = 10, size = h.size() / windows;
  std::vector<double> w;
  for (std::size_t i = 0; i < windows; ++i) w.push_back(WindowMean(h, i * size, (i + 1) * size));
  int rises = 0;
  for (std::size_t i = 1; i < windows; ++i) rises += w[i] > w[i - 1] + 0.01 * w[0] ? 1 : 0;
  const bool falls = w.back() < w.front();
  std::string text = "general entropy by tenths of the run:";
  for (double x : w) text.append(" ").append(Fixed(x, 3));
  text += " bits; " + std::to_string(rises) + " of 9 steps rise by more than 1%";
  return {{"the general entropy decreases during learning", text,
           falls && rises == 0 ? Verdict::kHolds : falls ? Verdict::kPartly : Verdict::kDoesNotHold}};
}

std::vector<ClaimCheck> Checks(const FigureData& figure, const Results& results) {
  const std::vector<CurveRef> c = Curves(figure, results);
  switch (figure.experiment->number) {
    case 1: {
      ClaimCheck proposed{c[3].first + " beats the three others", "", Verdict::kDoesNotHold};
      std::vector<Verdict> verdicts;
      for (int i = 0; i < 3; ++i) {
        const BeatResult r = Beats(*c[3].second, *c[i].second);
        verdicts.push_back(r.verdict);
        proposed.measured += (i ? " | vs " : "vs ") + c[i].first + ": " + BeatText(r);
      }
      proposed.verdict = Combine(verdicts);
      return {BeatCheck(c[1], c[0]), BeatCheck(c[2], c[0]), BeatCheck(c[2], c[1]), proposed};
    }
    case 2: return {BeatCheck(c[0], c[1]), BeatCheck(c[1], c[2]), BeatCheck(c[2], c[3])};
    case 3: return {BestCheck(c, 2, {kLateReward, kNashPath})};
    case 4: return {BestCheck(c, 0, {kLateReward, kNashPath})};
    case 5: return {BestCheck(c, 2, {kCollisions, kLateCollisions})};
    case 6: return {BestCheck(c, 0, {kCollisions, kLateCollisions})};
    case 7: return EntropyAndReward(*c[0].second);
    case 8: return GeneralEntropyFalls(*c[0].second);
    case 9: {
      // "an improvement is achievable": the better of the growing schedules.
      ClaimCheck a = BeatCheck(c[1], c[0]), b = BeatCheck(c[2], c[0]);
      ClaimCheck& best = a.verdict <= b.verdict ? a : b;
      best.measured += " (other schedule: " + (&best == &a ? b : a).statement + ": " +
                       VerdictText((&best == &a ? b : a).verdict) + ")";
      return {best};
    }
    default:
      return {BeatCheck(c[0], c[1]), BeatCheck(c[0], c[2]), BeatCheck(c[0], c[3]), BeatCheck(c[1], c[2]),
              BeatCheck(c[1], c[3])};
  }
}

}  // namespace

const char* VerdictText(Verdict verdict) {
  switch (verdict) {
    case Verdict::kHolds: return "HOLDS";
    case Verdict::kPartly: return "PARTLY";
    default: return "DOES NOT HOLD";
  }
}

Verdict Combine(const std::vector<Verdict>& verdicts) {
  LAMAS_CHECK(!verdicts.empty(), "nothing to combine");
  const auto all = [&](Verdict v) { return std::all_of(verdicts.begin(), verdicts.end(), [v](Verdict x) { return x == v; }); };
  if (all(Verdict::kHolds)) return Verdict::kHolds;
  return all(Verdict::kDoesNotHold) ? Verdict::kDoesNotHold : Verdict::kPartly;
}

BeatResult Beats(const CurveResult& a, const CurveResult& b) {
  BeatResult r;
  r.late_reward = CompareMeans(a.late_rewards(), b.late_rewards());
  r.nash_rate = CompareRates(a.nash_paths(), static_cast<int>(a.runs.size()), b.nash_paths(),
                             static_cast<int>(b.runs.size()));
  r.verdict = FromCount((r.late_reward.sign > 0) + (r.nash_rate.sign > 0), 2);
  return r;
}

Judgement JudgeFigure(const FigureData& figure, const Results& results) {
  Judgement j;
  j.checks = Checks(figure, results);
  std::vector<Verdict> verdicts;
  for (const ClaimCheck& c : j.checks) verdicts.push_back(c.verdict);
  j.verdict = Combine(verdicts);
  return j;
}

Speed SpeedOf(const CurveResult& curve) {
  Speed s;
  s.runs = static_cast<int>(curve.runs.size());
  std::vector<double> reached;
  for (const RunRecord& r : curve.runs) {
    if (r.episodes_to_nash >= 0) reached.push_back(r.episodes_to_nash);
  }
  s.reached = static_cast<int>(reached.size());
  if (reached.empty()) return s;
  s.median = Percentile(reached, 0.5);
  s.p10 = Percentile(reached, 0.1);
  s.p90 = Percentile(reached, 0.9);
  return s;
}

std::string DescribeCurve(const CurveResult& curve) {
  const MeanCi late = MeanWithCi(curve.late_rewards());
  const Speed speed = SpeedOf(curve);
  std::string text = "late reward " + Fixed(late.mean) + " [" + Fixed(late.lo) + ", " + Fixed(late.hi) +
                     "], Nash path " + std::to_string(curve.nash_paths()) + "/" +
                     std::to_string(curve.runs.size());
  if (speed.reached > 0) text += ", median " + Fixed(speed.median, 0) + " episodes to Nash";
  return text;
}

}  // namespace lamas
