#include "common/experiments/reproduce/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/core/error.hpp"

namespace lamas {
namespace {

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// Sample variance (n - 1); 0 for fewer than two values.
double Variance(const std::vector<double>& v, double mean) {
  if (v.size() < 2) return 0.0;
  double sum = 0.0;
  for (double x : v) sum += (x - mean) * (x - mean);
  return sum / static_cast<double>(v.size() - 1);
}

Comparison Compare(double a, double b, double se) {
  Comparison c{a, b, a - b, se, 0};
  // A zero standard error means both samples are constant: any gap is then exact.
  const double threshold = se > 0.0 ? kZ95 * se : 1e-12;
  if (c.diff > threshold) c.sign = 1;
  if (c.diff < -threshold) c.sign = -1;
  return c;
}

}  // namespace

MeanCi MeanWithCi(const std::vector<double>& values) {
  MeanCi r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return r;
  r.mean = Mean(values);
  const double half = kZ95 * std::sqrt(Variance(values, r.mean) / static_cast<double>(r.n));
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  return r;
}

double Percentile(std::vector<double> values, double q) {
  LAMAS_CHECK(!values.empty(), "a percentile of an empty sample");
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double t = position - static_cast<double>(below);
  return values[below] + t * (values[above] - values[below]);
}

MeanCi WilsonInterval(int successes, int trials) {
  MeanCi r;
  r.n = trials;
  if (trials <= 0) return r;
  const double n = trials;
  const double p = successes / n;
  const double z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = kZ95 * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  r.mean = p;
  r.lo = std::max(0.0, centre - half);
  r.hi = std::min(1.0, centre + half);
  return r;
}

Comparison CompareMeans(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = Mean(a);
  const double mb = Mean(b);
  const double se = std::sqrt((a.empty() ? 0.0 : Variance(a, ma) / a.size()) +
                              (b.empty() ? 0.0 : Variance(b, mb) / b.size()));
  return Compare(ma, mb, se);
}

Comparison CompareRates(int successes_a, int trials_a, int successes_b, int trials_b) {
  LAMAS_CHECK(trials_a > 0 && trials_b > 0, "a rate needs at least one trial");
  const double pa = static_cast<double>(successes_a) / trials_a;
  const double pb = static_cast<double>(successes_b) / trials_b;
  return Compare(pa, pb, std::sqrt(pa * (1 - pa) / trials_a + pb * (1 - pb) / trials_b));
}

double Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  LAMAS_CHECK(x.size() == y.size(), "correlation of series of different lengths");
  const double mx = Mean(x);
  const double my = Mean(y);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx <= 0.0 || syy <= 0.0 ? 0.0 : sxy / std::sqrt(sxx * syy);
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace lamas
