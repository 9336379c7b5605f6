// File: number_text.hpp
// Numbers as text. ShortestText is the shortest decimal that reads back as the
// same double (std::to_chars), so a parameter written and parsed again is exact:
// 0.05 stays "0.05", not "0.050000000000000003". RoundedText keeps
// `significant` digits, for measured figures whose last digits are noise.
// GeneralText is printf's "%.*g" (and so what an ostream with that precision
// writes), by std::to_chars, which the standard defines to give printf's
// characters, without printf's arbitrary-precision arithmetic.
//
//   ShortestText(0.05) == "0.05";  RoundedText(2.0 / 3.0, 4) == "0.6667"
//   GeneralText(2.0 / 3.0, 10) == "0.6666666667"
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lamas {

std::string ShortestText(double value);
std::string RoundedText(double value, int significant);
std::string GeneralText(double value, int precision);

// The whole of `text` as a number, or nullopt (no leading '+', no spaces).
std::optional<double> ParseDouble(std::string_view text);
std::optional<long long> ParseInteger(std::string_view text);

}  // namespace lamas
