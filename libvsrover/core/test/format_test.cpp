// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/format.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/units.h"

namespace vsr {
namespace {

double parse(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(r.ec, std::errc()) << s;
  EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
  return v;
}

TEST(FormatNumber, SixSignificantDigitsLikePrintf) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(0.09), "0.09");
  EXPECT_EQ(formatNumber(2.0), "2");
  EXPECT_EQ(formatNumber(-0.25), "-0.25");
  EXPECT_EQ(formatNumber(1.23456789), "1.23457");
  EXPECT_EQ(formatNumber(1e308), "1e+308");  // not 309 digits
  EXPECT_EQ(formatNumber(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

// The same text as printf's %.*g, the format the messages used before there was one formatter.
TEST(FormatNumber, EqualsPrintfG) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    for (int digits : {3, 6, 17}) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      EXPECT_EQ(formatNumber(v, digits), buf);
    }
  }
}

TEST(FormatNumber, SeventeenDigitsReadBackAsTheSameDouble) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 500; ++i) {
    const double v = u(rng);
    EXPECT_EQ(parse(formatNumber(v, 17)), v);
  }
}

TEST(FormatFixed, DecimalsAsAsked) {
  EXPECT_EQ(formatFixed(1.23456, 2), "1.23");
  EXPECT_EQ(formatFixed(2.0, 3), "2.000");
  EXPECT_EQ(formatFixed(-0.5, 0), "-0");          // to_chars rounds half to even, keeps the sign
  EXPECT_EQ(formatFixed(1e308, 1).size(), 311U);  // 309 digits, the point, one decimal: whole
  EXPECT_EQ(formatFixed(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
  EXPECT_EQ(formatFixed(3.14159, -4), "3");
  EXPECT_EQ(formatFixed(0.1, 40).size(), 19U);  // clamped to 17 decimals
}

TEST(FormatFixedOr, NotFiniteGivesTheText) {
  EXPECT_EQ(formatFixedOr(1.5, 1, "n/a"), "1.5");
  EXPECT_EQ(formatFixedOr(std::numeric_limits<double>::quiet_NaN(), 1, "n/a"), "n/a");
  EXPECT_EQ(formatFixedOr(-std::numeric_limits<double>::infinity(), 1, "-"), "-");
}

TEST(Units, DegreesAndRadians) {
  EXPECT_DOUBLE_EQ(radians(180.0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(degrees(std::numbers::pi / 2.0), 90.0);
  EXPECT_DOUBLE_EQ(degrees(radians(37.5)), 37.5);
  static_assert(radians(0.0) == 0.0);
}

TEST(FormatExcerpt, ShortTextStaysAsItIs) {
  EXPECT_EQ(formatExcerpt("max_speed"), "max_speed");
  EXPECT_EQ(formatExcerpt(""), "");
  EXPECT_EQ(formatExcerpt("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac");  // UTF-8 kept
}

TEST(FormatExcerpt, LongTextIsCutAndItsLengthGiven) {
  const std::string big(1 << 20, 'x');
  const std::string e = formatExcerpt(big);
  EXPECT_EQ(e, std::string(60, 'x') + "... (1048576 bytes)");
  EXPECT_EQ(formatExcerpt("abcdef", 3), "abc... (6 bytes)");
  // Never inside a character: the two-byte character that would cross the limit is left out.
  EXPECT_EQ(formatExcerpt("ab\xc3\xa9", 3), "ab... (4 bytes)");
}

TEST(FormatExcerpt, ControlCharactersAndBytesThatAreNotUtf8AreEscaped) {
  EXPECT_EQ(formatExcerpt(std::string("a\0b\n\x7f", 5)), "a\\x00b\\x0a\\x7f");
  EXPECT_EQ(formatExcerpt("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(formatExcerpt("\xc3"), "\\xc3");                    // truncated sequence
  EXPECT_EQ(formatExcerpt("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate is not UTF-8
  EXPECT_EQ(formatExcerpt("\xc0\xaf"), "\\xc0\\xaf");           // over-long form
}

TEST(ParseFiniteNumber, OnlyWholeFiniteTextIsANumber) {
  EXPECT_EQ(parseFiniteNumber("-1e+300"), -1e300);
  EXPECT_EQ(parseFiniteNumber("12.5"), 12.5);
  EXPECT_EQ(parseFiniteNumber("0"), 0.0);
  for (const char* bad :
       {"", "abc", "12abc", " 1", "1 ", "+1", "nan", "NaN", "inf", "-inf", "1e999", "1,5"}) {
    EXPECT_FALSE(parseFiniteNumber(bad)) << bad;
  }
}

}  // namespace
}  // namespace vsr
