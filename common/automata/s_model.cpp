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

void UpdateSModel(std::span<double> p, int chosen, double beta, const LinearScheme& scheme) {
  const int r = static_cast<int>(p.size());
  LAMAS_CHECK(chosen >= 0 && chosen < r, "action out of range");
  LAMAS_CHECK(beta >= 0.0 && beta <= 1.0, "beta outside [0, 1]");
  if (r == 1) return;  // a single action is certain whatever the response
  const double reward = scheme.a * (1.0 - beta);
  const double penalty = scheme.b * beta;
  const double spread = penalty / (r - 1);
  double sum = 0.0;
  for (int j = 0; j < r; ++j) {
    double q = p[j];
    if (j == chosen) {
      q += reward * (1.0 - q) - penalty * q;
    } else {
      q += -reward * q + spread - penalty * q;
    }
    q = q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
    p[j] = q;
    sum += q;
  }
  LAMAS_CHECK(std::isfinite(sum) && sum > 0.0, "probability vector degenerated");
  const double inverse = 1.0 / sum;
  for (double& q : p) q *= inverse;
}

int SelectAction(std::span<const double> p, double u) {
  double cumulative = 0.0;
  const int last = static_cast<int>(p.size()) - 1;
  for (int j = 0; j < last; ++j) {
    cumulative += p[j];
    if (u < cumulative) return j;
  }
  return last;
}

int GreedyAction(std::span<const double> p) {
  int best = 0;
  for (int j = 1; j < static_cast<int>(p.size()); ++j) {
    if (p[j] > p[best]) best = j;
  }
  return best;
}

}  // namespace lamas
