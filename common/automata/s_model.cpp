#include "common/automata/s_model.hpp"

#include <cmath>
#include <sstream>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"

namespace lamas {

std::string LinearScheme::name() const {
  if (b == 0.0) return "L_R-I";
  if (b == a) return "L_R-P";
  if (b < a) return "L_R-eP";
  std::ostringstream text;
  text << "linear(a=" << a << ", b=" << b << ")";
  return text.str();
}

namespace internal {

RewardInactionFixedPoint::RewardInactionFixedPoint(double reward) {
  // The least m in [0, 2^52] with fl(m reward) >= 0.49 (2^52 when there is
  // none): fl(m reward) does not decrease as m grows, so a bisection finds it.
  std::uint64_t low = 0;
  std::uint64_t high = kMinNormalBits;
  while (low < high) {
    const std::uint64_t mid = low + (high - low) / 2;
    if (static_cast<double>(mid) * reward >= 0.49) {
      high = mid;
    } else {
      low = mid + 1;
    }
  }
  bound_ = low;
}

}  // namespace internal

void ValidateScheme(const LinearScheme& scheme) {
  if (!(scheme.a > 0.0 && scheme.a <= 1.0)) {
    throw ParameterError("a", "must be in (0, 1], got " + ShortestText(scheme.a));
  }
  if (!(scheme.b >= 0.0 && scheme.b <= 1.0)) {
    throw ParameterError("b", "must be in [0, 1], got " + ShortestText(scheme.b));
  }
}

}  // namespace lamas
