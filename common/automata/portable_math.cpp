#include "common/automata/portable_math.hpp"

#include <cmath>

#include "common/core/error.hpp"

namespace lamas {

namespace internal {
double Log2Special(double x) {
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (x > 0.0) return x;  // +inf
  return std::numeric_limits<double>::quiet_NaN();  // negative or NaN
}
}  // namespace internal

namespace {
// ln x for x > 0 finite, as a pair: E ln 2 + ln m with x = 2^E m, m in [sqrt(2)/2, sqrt(2)).
dd::Pair Ln(double x) {
  int exponent = 0;
  double m = std::frexp(x, &exponent);  // exact: x = m 2^exponent, m in [1/2, 1)
  if (m < 0.70710678118654752) {
    m *= 2.0;
    exponent -= 1;
  }
  return dd::Add(dd::Mul(dd::kLn2, {static_cast<double>(exponent), 0.0}), dd::LnNearOne({m, 0.0}));
}

// e^y for |y.hi| <= 709: y = n ln 2 + r with |r| <= ln(2)/2 (plus rounding), e^r by its series.
double Exp(dd::Pair y) {
  const double n = std::nearbyint(y.hi * dd::kInverseLn2.hi);  // round to nearest, ties to even
  const dd::Pair r = dd::Add(y, dd::Mul(dd::kLn2, {-n, 0.0}));
  dd::Pair sum{1.0, 0.0};
  for (int k = 27; k >= 1; --k) sum = dd::Add({1.0, 0.0}, dd::Mul(dd::Div(r, {static_cast<double>(k), 0.0}), sum));
  return std::ldexp(sum.hi + sum.lo, static_cast<int>(n));  // scaling by 2^n is exact unless subnormal
}
}  // namespace

double Pow(double base, double exponent) {
  LAMAS_CHECK(base > 0.0 && std::isfinite(base) && std::isfinite(exponent), "Pow needs base > 0 and finite numbers");
  if (exponent == 0.0 || base == 1.0) return 1.0;
  const dd::Pair y = dd::Mul(Ln(base), {exponent, 0.0});
  if (y.hi > 709.8) return std::numeric_limits<double>::infinity();
  if (y.hi < -745.2) return 0.0;
  return Exp(y);
}

}  // namespace lamas
