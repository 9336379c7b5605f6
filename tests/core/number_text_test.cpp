#include "common/core/number_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

namespace lamas {
namespace {

std::string Printf(double value, int precision) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}

std::string Streamed(double value, int precision) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

// GeneralText replaces printf (and ostream <<) where outputs are written, so
// it must give their very characters: over doubles of every exponent (their
// bit patterns drawn uniformly), round numbers, ties of the shorter
// precisions, subnormals and the special values, at every precision 1-17.
TEST(NumberText, GeneralTextWritesWhatPrintfsPercentGWrites) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.5,
                                2.5,
                                0.125,
                                1e21,
                                1e-5,
                                123456.5,
                                99.5,
                                0.1,
                                1.0 / 3.0,
                                100.0 / 101.0,
                                5e-324,
                                2.2250738585072014e-308,
                                std::numeric_limits<double>::max(),
                                inf,
                                -inf,
                                std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(12);
  for (int i = 0; i < 20'000; ++i) values.push_back(std::bit_cast<double>(rng()));
  for (int i = 0; i < 5'000; ++i)
    values.push_back(static_cast<double>(rng() % 2'000'001) / 1000.0 - 1000.0);
  int compared = 0;
  for (const double v : values) {
    for (int precision = 1; precision <= 17; ++precision) {
      ASSERT_EQ(GeneralText(v, precision), Printf(v, precision)) << "precision " << precision;
      ASSERT_EQ(GeneralText(v, precision), Streamed(v, precision)) << "precision " << precision;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 17 * static_cast<int>(values.size()));
  EXPECT_EQ(GeneralText(2.0 / 3.0, 10), "0.6666666667");
}

TEST(NumberText, RoundedTextKeepsTheDigitsAndReadsBackAsTheShortestForm) {
  EXPECT_EQ(RoundedText(2.0 / 3.0, 4), "0.6667");
  EXPECT_EQ(RoundedText(1234567.0, 3), "1230000");
  EXPECT_EQ(RoundedText(0.05, 3), "0.05");
  EXPECT_EQ(RoundedText(std::numeric_limits<double>::infinity(), 3), "inf");
}

}  // namespace
}  // namespace lamas
