// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/range_fit.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

constexpr double kA = 320.8;  // f * baseline of the paper-like cameras (px * m)
constexpr double kD0 = 0.7;

std::vector<RangeSample> twelveTargets(double noisePx, unsigned seed, bool withDistant = true) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noisePx);
  std::vector<RangeSample> s;
  const double z[] = {2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0};
  for (double d : z) {
    s.push_back(RangeSample{"t" + std::to_string(s.size() + 1), kA / d + kD0 + noise(rng), d});
  }
  if (withDistant) s.push_back(RangeSample{"far", kD0 + noise(rng), INFINITY});
  return s;
}

TEST(RangeFit, InverseRecoversParametersFromNoisyTargets) {
  const RangeFit f = fitRangeModel(RangeModelKind::kInverse, twelveTargets(0.15, 3));
  EXPECT_NEAR(f.model.params()[0], kA, 2.0);
  EXPECT_NEAR(f.model.params()[1], kD0, 0.3);
  EXPECT_EQ(f.report.used, 12);
  EXPECT_EQ(f.report.looCount, 11);
  EXPECT_NEAR(f.report.disparitySigma, 0.15, 0.1);
  EXPECT_LT(f.report.maxRelative, 0.02);
  EXPECT_GE(f.report.looRmsRelative, f.report.rmsRelative * 0.9);  // held out is no better
  // sigma from the fit is consistent with the residuals at 10 m: |dZ/dd| * sigma_d
  const RangeEstimate e = f.model.estimate(kA / 10.0 + kD0);
  EXPECT_NEAR(e.range, 10.0, 0.2);
  EXPECT_GT(e.sigma, 0.3 * 100.0 / kA * 0.15);
  EXPECT_LT(e.sigma, 3.0 * 100.0 / kA * 0.15 + 0.1);
}

TEST(RangeFit, Poly4FitsFiniteTargetsOnly) {
  const RangeFit f = fitRangeModel(RangeModelKind::kPoly4, twelveTargets(0.1, 5));
  EXPECT_EQ(f.report.used, 11);
  // A quartic in d cannot follow 1/d over a 5:1 span exactly: ~1-2 % model error at 2-10 m.
  EXPECT_LT(f.report.maxRelative, 0.03);
  for (double z : {2.2, 4.5, 7.5}) {
    const RangeEstimate e = f.model.estimate(kA / z + kD0);
    ASSERT_TRUE(e.valid) << e.reason;
    EXPECT_NEAR(e.range, z, 0.04 * z);
  }
  // Monotonic over the calibrated range (the constructor checks; sample it here too).
  for (int i = 0; i <= 200; ++i) {
    const double d =
        f.model.calibratedMin() + (f.model.calibratedMax() - f.model.calibratedMin()) * i / 200.0;
    EXPECT_LT(f.model.slopeAt(d), 0.0) << d;
  }
  // The plain quartic (no monotonicity penalty) is refused on the same targets.
  RangeFitOptions plain;
  plain.constrainMonotonic = false;
  EXPECT_THROW((void)fitRangeModel(RangeModelKind::kPoly4, twelveTargets(0.0, 5), plain),
               InvalidArgument);
}

TEST(RangeFit, ExactDataGivesZeroResiduals) {
  const RangeFit f = fitRangeModel(RangeModelKind::kInverse, twelveTargets(0.0, 1));
  EXPECT_NEAR(f.model.params()[0], kA, 1e-6);
  EXPECT_NEAR(f.model.params()[1], kD0, 1e-6);
  EXPECT_LT(f.report.maxError, 1e-6);
  EXPECT_LT(f.report.looMaxError, 1e-6);
}

TEST(RangeFit, RobustLossResistsOneFalseMatch) {
  std::vector<RangeSample> s = twelveTargets(0.1, 7);
  s[5].disparity += 4.0;  // a false match at 5 m (still decreasing with distance)
  const RangeFit plain = fitRangeModel(RangeModelKind::kInverse, s);
  RangeFitOptions o;
  o.loss = RobustLoss::kCauchy;
  const RangeFit robust = fitRangeModel(RangeModelKind::kInverse, s, o);
  EXPECT_LT(std::abs(robust.model.params()[0] - kA), std::abs(plain.model.params()[0] - kA));
  EXPECT_EQ(robust.report.loss, "cauchy");
}

TEST(RangeFit, RejectsBadTargetLists) {
  auto message = [](const std::vector<RangeSample>& s, RangeModelKind k) {
    try {
      (void)fitRangeModel(k, s);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::vector<RangeSample> s = twelveTargets(0.0, 1);
  std::vector<RangeSample> few(s.begin(), s.begin() + 5);
  EXPECT_NE(message(few, RangeModelKind::kPoly4).find("too few targets for the poly4"),
            std::string::npos);
  std::vector<RangeSample> two(s.begin(), s.begin() + 2);
  EXPECT_NE(message(two, RangeModelKind::kInverse).find("too few"), std::string::npos);

  std::vector<RangeSample> dup = s;
  dup[3].distance = dup[2].distance;
  EXPECT_NE(message(dup, RangeModelKind::kInverse).find("same distance"), std::string::npos);

  std::vector<RangeSample> swapped = s;
  std::swap(swapped[4].disparity, swapped[6].disparity);
  const std::string m = message(swapped, RangeModelKind::kInverse);
  EXPECT_NE(m.find("does not decrease"), std::string::npos) << m;
  EXPECT_NE(m.find("t5"), std::string::npos) << m;

  std::vector<RangeSample> nan = s;
  nan[1].disparity = NAN;
  EXPECT_NE(message(nan, RangeModelKind::kInverse).find("not finite"), std::string::npos);
  std::vector<RangeSample> neg = s;
  neg[1].distance = -2.0;
  EXPECT_NE(message(neg, RangeModelKind::kInverse).find("positive"), std::string::npos);
  std::vector<RangeSample> names = s;
  names[1].name = names[0].name;
  EXPECT_NE(message(names, RangeModelKind::kInverse).find("twice"), std::string::npos);
}

TEST(RangeFit, RefusesNonMonotonicPolynomialFit) {
  // Ranges that rise and fall with disparity cannot be fitted by a decreasing curve...
  std::vector<RangeSample> s;
  s.reserve(7);
  const double z[] = {2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};
  const double d[] = {160.0, 150.0, 60.0, 58.0, 57.0, 56.0, 20.0};  // decreasing, but a wild kink
  for (int i = 0; i < 7; ++i) s.push_back(RangeSample{"k" + std::to_string(i), d[i], z[i]});
  try {
    (void)fitRangeModel(RangeModelKind::kPoly4, s);
    FAIL() << "a wiggling polynomial was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("not monotonic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsr
