#include "common/core/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace lamas {

std::string ShortestText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string RoundedText(double value, int significant) {
  if (!std::isfinite(value)) return ShortestText(value);
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  // Through a double again, so the text is also the shortest form of what it says.
  return ShortestText(*ParseDouble(buffer));
}

std::optional<double> ParseDouble(std::string_view text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<long long> ParseInteger(std::string_view text) {
  long long value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

}  // namespace lamas
