#include "common/core/number_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "common/core/error.hpp"

namespace lamas {

std::string ShortestText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string RoundedText(double value, int significant) {
  if (!std::isfinite(value)) return ShortestText(value);
  // Through a double again, so the text is also the shortest form of what it says.
  return ShortestText(*ParseDouble(GeneralText(value, significant)));
}

std::string GeneralText(double value, int precision) {
  char buffer[400];  // %.17g of the longest double, with room for larger precisions' zeros
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, precision);
  LAMAS_CHECK(result.ec == std::errc(), "a precision too large for GeneralText");
  return std::string(buffer, result.ptr);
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
