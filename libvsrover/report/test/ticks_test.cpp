// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/ticks.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

// Whether v is 1, 2 or 5 times a power of ten.
bool isNice(double v) {
  const double mantissa = v / std::pow(10.0, std::floor(std::log10(v) + 1e-12));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(mantissa - m) < 1e-9 * m) return true;
  }
  return false;
}

bool isMultiple(double v, double step) {
  const double k = v / step;
  return std::abs(k - std::round(k)) < 1e-6;
}

TEST(Ticks, NiceStepIsTheSmallest125StepWithinTheTargetCount) {
  for (double span : {0.003, 0.7, 1.0, 3.3, 10.0, 47.0, 999.0, 12345.0}) {
    for (int target : {1, 2, 4, 6, 10}) {
      const double step = niceStep(span, target);
      EXPECT_TRUE(isNice(step)) << span << " " << target << " -> " << step;
      EXPECT_LE(span / step, target * (1 + 1e-9)) << span << " " << target;
      // The next smaller nice step would give too many intervals.
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
      const double smaller = step * (mantissa > 4 ? 0.4 : 0.5);
      EXPECT_GT(span / smaller, target) << span << " " << target << " step " << step;
    }
  }
  EXPECT_THROW((void)niceStep(0.0, 5), InvalidArgument);
  EXPECT_THROW((void)niceStep(1.0, 0), InvalidArgument);
  EXPECT_THROW((void)niceStep(std::nan(""), 5), InvalidArgument);
}

TEST(Ticks, ExpandedTicksAreNiceNumbersCoveringTheRange) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> centre(-1000.0, 1000.0);
  std::uniform_real_distribution<double> logWidth(-4.0, 4.0);
  for (int i = 0; i < 300; ++i) {
    const double lo = centre(rng);
    const double hi = lo + std::pow(10.0, logWidth(rng));
    const Ticks t = niceTicks(lo, hi, 6, true);
    ASSERT_GE(t.values.size(), 2U) << lo << " " << hi;
    EXPECT_TRUE(isNice(t.step)) << t.step;
    EXPECT_LE(t.lo, lo);
    EXPECT_GE(t.hi, hi);
    EXPECT_DOUBLE_EQ(t.values.front(), t.lo);
    EXPECT_DOUBLE_EQ(t.values.back(), t.hi);
    EXPECT_LE(static_cast<int>(t.values.size()) - 1, 6 + 2) << lo << " " << hi;
    ASSERT_EQ(t.labels.size(), t.values.size());
    for (std::size_t k = 0; k < t.values.size(); ++k) {
      EXPECT_TRUE(isMultiple(t.values[k], t.step)) << t.values[k] << " step " << t.step;
      if (k > 0) {
        EXPECT_NEAR(t.values[k] - t.values[k - 1], t.step, t.step * 1e-6);
      }
      // The label reads back as the value.
      EXPECT_NEAR(std::stod(t.labels[k]), t.values[k], t.step * 1e-6) << t.labels[k];
    }
  }
}

TEST(Ticks, FixedRangeTicksStayInside) {
  const Ticks t = niceTicks(0.13, 0.91, 5, false);
  EXPECT_DOUBLE_EQ(t.lo, 0.13);
  EXPECT_DOUBLE_EQ(t.hi, 0.91);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  ASSERT_EQ(t.values.size(), 4U);  // 0.2 0.4 0.6 0.8
  EXPECT_NEAR(t.values.front(), 0.2, 1e-12);
  EXPECT_NEAR(t.values.back(), 0.8, 1e-12);
  EXPECT_EQ(t.labels.front(), "0.2");
  EXPECT_EQ(t.labels.back(), "0.8");
}

TEST(Ticks, ZeroWidthRangesAreWidened) {
  const Ticks at5 = niceTicks(5.0, 5.0, 6, true);
  EXPECT_LT(at5.lo, 5.0);
  EXPECT_GT(at5.hi, 5.0);
  const Ticks at0 = niceTicks(0.0, 0.0, 6, true);
  EXPECT_LE(at0.lo, -1.0);
  EXPECT_GE(at0.hi, 1.0);
  EXPECT_THROW((void)niceTicks(2.0, 1.0), InvalidArgument);
  EXPECT_THROW((void)niceTicks(0.0, INFINITY), InvalidArgument);
}

TEST(Ticks, LogTicksAreDecadesWithTwoAndFiveWhenNarrow) {
  const Ticks wide = logTicks(0.03, 4000.0, true);
  EXPECT_DOUBLE_EQ(wide.lo, 0.01);
  EXPECT_DOUBLE_EQ(wide.hi, 10000.0);
  ASSERT_EQ(wide.values.size(), 7U);
  for (std::size_t k = 1; k < wide.values.size(); ++k) {
    EXPECT_NEAR(wide.values[k] / wide.values[k - 1], 10.0, 1e-9);
  }
  EXPECT_EQ(wide.labels.front(), "0.01");
  EXPECT_EQ(wide.labels.back(), "10000");

  const Ticks narrow = logTicks(2.0, 40.0, true);
  const std::vector<double> expected = {1, 2, 5, 10, 20, 50, 100};
  ASSERT_EQ(narrow.values.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(narrow.values[k], expected[k], 1e-9);

  const Ticks many = logTicks(1e-10, 1e10, true);
  EXPECT_LE(many.values.size(), 11U);
  EXPECT_GE(many.values.size(), 3U);
  EXPECT_THROW((void)logTicks(0.0, 10.0), InvalidArgument);
  EXPECT_THROW((void)logTicks(-1.0, 10.0), InvalidArgument);
}

TEST(Ticks, LabelsUseTheDecimalsTheStepNeeds) {
  EXPECT_EQ(formatTick(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(formatTick(-1e-17, 0.1), "0");
  EXPECT_EQ(formatTick(1500.0, 500.0), "1500");
  EXPECT_EQ(formatTick(0.25, 0.05), "0.25");
  EXPECT_EQ(formatTick(-3.0, 1.0), "-3");
  EXPECT_EQ(formatTick(2e6, 1e6), "2e+06");
  EXPECT_EQ(formatTick(2.5e-5, 5e-6), "2.5e-05");
}

}  // namespace
}  // namespace vsr::report
