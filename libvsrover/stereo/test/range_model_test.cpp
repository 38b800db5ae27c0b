// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/range_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

RangeModel inverseModel(double a, double d0, double dMin, double dMax) {
  return RangeModel(RangeModelKind::kInverse, {a, d0}, Eigen::Matrix2d::Zero(), 0.2, dMin, dMax,
                    0.0, 1.0, 0.1);
}

TEST(RangeModel, InverseEvaluatesAndInverts) {
  const RangeModel m = inverseModel(320.0, 1.0, 1.0, 161.0);
  EXPECT_NEAR(m.rangeAt(161.0), 2.0, 1e-12);
  EXPECT_NEAR(m.rangeAt(33.0), 10.0, 1e-12);
  EXPECT_NEAR(m.disparityAt(4.0), 81.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.disparityAt(INFINITY), 1.0);
  EXPECT_NEAR(m.slopeAt(81.0), -320.0 / (80.0 * 80.0), 1e-12);
}

TEST(RangeModel, SigmaGrowsWithRangeAndIncludesCovariance) {
  const RangeModel m = inverseModel(320.0, 1.0, 1.0, 161.0);
  const RangeEstimate near = m.estimate(161.0);
  const RangeEstimate far = m.estimate(33.0);
  ASSERT_TRUE(near.valid);
  ASSERT_TRUE(far.valid);
  // sigma = |dZ/dd| * 0.2 px with no parameter uncertainty
  EXPECT_NEAR(near.sigma, 320.0 / (160.0 * 160.0) * 0.2, 1e-12);
  EXPECT_NEAR(far.sigma, 320.0 / (32.0 * 32.0) * 0.2, 1e-12);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  cov(0, 0) = 4.0;  // sigma_a = 2
  const RangeModel withCov(RangeModelKind::kInverse, {320.0, 1.0}, cov, 0.2, 1.0, 161.0, 0, 1, 0.1);
  EXPECT_GT(withCov.estimate(33.0).sigma, far.sigma);
  EXPECT_NEAR(withCov.estimate(33.0).sigma, std::hypot(320.0 / (32.0 * 32.0) * 0.2, 2.0 / 32.0),
              1e-12);
}

TEST(RangeModel, FlagsExtrapolationAndRefusesFarBeyond) {
  const RangeModel m = inverseModel(320.0, 0.0, 32.0, 160.0);  // 2 .. 10 m, margin 12.8 px
  EXPECT_EQ(m.estimate(100.0).status, RangeStatus::kOk);
  const RangeEstimate ex = m.estimate(25.0);
  EXPECT_EQ(ex.status, RangeStatus::kExtrapolated);
  EXPECT_TRUE(ex.valid);
  EXPECT_TRUE(ex.extrapolated);
  const RangeEstimate far = m.estimate(10.0);
  EXPECT_EQ(far.status, RangeStatus::kOutOfRange);
  EXPECT_FALSE(far.valid);
  EXPECT_TRUE(std::isnan(far.range));
  EXPECT_NE(far.reason.find("calibrated range"), std::string::npos) << far.reason;
  EXPECT_EQ(m.estimate(200.0).status, RangeStatus::kOutOfRange);
  EXPECT_EQ(m.estimate(NAN).status, RangeStatus::kInvalidInput);
}

TEST(RangeModel, BeyondInfinityIsRefused) {
  const RangeModel m = inverseModel(320.0, 1.0, 0.9, 160.0);
  const RangeEstimate e = m.estimate(0.5);
  EXPECT_EQ(e.status, RangeStatus::kBeyondInfinity);
  EXPECT_FALSE(e.valid);
}

TEST(RangeModel, RefusesNonMonotonicPolynomial) {
  // Z = 5 - 2 t + 3 t^2 over t in [-1, 1]: slope 6t - 2 > 0 for t > 1/3: not monotonic.
  EXPECT_THROW(RangeModel(RangeModelKind::kPoly4, {5, -2, 3, 0, 0}, Eigen::MatrixXd::Zero(5, 5),
                          0.1, 32.0, 160.0, 96.0, 64.0, 0.1),
               InvalidArgument);
  // Z = 5 - 3 t: fine.
  const RangeModel ok(RangeModelKind::kPoly4, {5, -3, 0, 0, 0}, Eigen::MatrixXd::Zero(5, 5), 0.1,
                      32.0, 160.0, 96.0, 64.0, 0.1);
  EXPECT_NEAR(ok.rangeAt(96.0), 5.0, 1e-12);
  EXPECT_NEAR(ok.disparityAt(ok.rangeAt(70.0)), 70.0, 1e-6);
}

TEST(RangeModel, RejectsBadInverseParameters) {
  EXPECT_THROW(inverseModel(-320.0, 0.0, 32.0, 160.0), InvalidArgument);
  EXPECT_THROW(inverseModel(320.0, 200.0, 32.0, 160.0), InvalidArgument);
  EXPECT_THROW(inverseModel(320.0, 0.0, 160.0, 32.0), InvalidArgument);
  EXPECT_THROW(RangeModel(RangeModelKind::kInverse, {320.0}, Eigen::MatrixXd::Zero(1, 1), 0.1, 32,
                          160, 0, 1, 0.1),
               InvalidArgument);
}

TEST(RangeModel, NamesRoundTrip) {
  EXPECT_EQ(parseRangeModelKind(rangeModelName(RangeModelKind::kPoly4)), RangeModelKind::kPoly4);
  EXPECT_THROW(parseRangeModelKind("cubic"), InvalidArgument);
}

}  // namespace
}  // namespace vsr
