// File: stats.hpp
// The statistics of the reproduction report: means with normal-approximation 95%
// confidence intervals (what the CSVs and figures show), percentiles, Wilson
// intervals for trial percentages (Tables 1-2), and the two-sample comparisons
// behind every "A beats B" verdict. A difference counts only when it exceeds 1.96
// standard errors, so a verdict is never decided by noise at a fixed seed.
//
// Example:
//   MeanCi late = MeanWithCi({80.0, 100.0, 96.0});
//   Comparison c = CompareMeans(proposed_late, entropy_late);  // c.sign: +1 a > b
#pragma once

#include <string>
#include <vector>

namespace lamas {

inline constexpr double kZ95 = 1.959963984540054;

struct MeanCi {
  double mean = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  int n = 0;
};

// Mean and mean -/+ 1.96 standard errors (sample standard deviation); n = 0 gives 0s.
MeanCi MeanWithCi(const std::vector<double>& values);

// Linear interpolation between order statistics (numpy's default); q in [0, 1].
// Throws ContractViolation on an empty sample.
double Percentile(std::vector<double> values, double q);

// Wilson score interval of k successes in n trials, as fractions.
MeanCi WilsonInterval(int successes, int trials);

// a - b with its standard error; sign is +1 (a significantly larger), -1 (a
// significantly smaller) or 0 (|diff| <= 1.96 se, or both samples constant and equal).
struct Comparison {
  double a = 0.0;
  double b = 0.0;
  double diff = 0.0;
  double se = 0.0;
  int sign = 0;
};

// Welch-style: se = sqrt(var_a / n_a + var_b / n_b).
Comparison CompareMeans(const std::vector<double>& a, const std::vector<double>& b);
// Two proportions k/n: se = sqrt(pa(1-pa)/na + pb(1-pb)/nb).
Comparison CompareRates(int successes_a, int trials_a, int successes_b, int trials_b);

// Pearson correlation of two equally long series (0 when either is constant).
double Correlation(const std::vector<double>& x, const std::vector<double>& y);

// "12.3" style fixed-point text for reports.
std::string Fixed(double value, int decimals = 1);

}  // namespace lamas
