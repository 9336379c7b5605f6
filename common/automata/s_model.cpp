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

void ValidateScheme(const LinearScheme& scheme) {
  if (!(scheme.a > 0.0 && scheme.a <= 1.0)) {
    throw ParameterError("a", "must be in (0, 1], got " + ShortestText(scheme.a));
  }
  if (!(scheme.b >= 0.0 && scheme.b <= 1.0)) {
    throw ParameterError("b", "must be in [0, 1], got " + ShortestText(scheme.b));
  }
}

}  // namespace lamas
