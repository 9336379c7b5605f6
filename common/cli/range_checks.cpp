#include "common/cli/range_checks.hpp"

#include <limits>
#include <optional>
#include <string>

#include "common/core/number_text.hpp"

namespace lamas {
namespace {

CLI::Validator Check(std::string words, bool (*within)(double, double, double), double min,
                     double max) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> v = ParseDouble(text);
        if (v && within(*v, min, max)) return "";
        return words + ", got " + text;
      },
      words);
}

}  // namespace

CLI::Validator AtLeast(double min) {
  return Check(
      "must be >= " + ShortestText(min), [](double v, double lo, double) { return v >= lo; }, min,
      std::numeric_limits<double>::infinity());
}

CLI::Validator Above(double min) {
  return Check(
      "must be > " + ShortestText(min), [](double v, double lo, double) { return v > lo; }, min,
      std::numeric_limits<double>::infinity());
}

CLI::Validator InRange(double min, double max) {
  return Check(
      "must be in [" + ShortestText(min) + ", " + ShortestText(max) + "]",
      [](double v, double lo, double hi) { return v >= lo && v <= hi; }, min, max);
}

}  // namespace lamas
