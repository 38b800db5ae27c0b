// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/drive_law.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/core/numbers.h"
#include "vsrover/core/units.h"

namespace vsr::control {
namespace {

DriveInput at(double range, double bearing = 0.0) {
  DriveInput in;
  in.range = range;
  in.sigma = 0.01;
  in.bearing = bearing;
  in.tiltRange = kNaN;
  in.rangeFresh = true;
  return in;
}

TEST(DriveLaw, BandsSetTheSpeedByRange) {
  const DriveLaw law{DriveLawOptions{}};
  EXPECT_DOUBLE_EQ(law.decide(at(10.0)).v, 0.08);
  EXPECT_DOUBLE_EQ(law.decide(at(5.0)).v, 0.06);
  EXPECT_DOUBLE_EQ(law.decide(at(2.5)).v, 0.04);
  DriveInput none = at(kNaN);
  EXPECT_DOUBLE_EQ(law.decide(none).v, DriveLawOptions{}.noRangeSpeed);
}

TEST(DriveLaw, SteersToHoldThePanOffsetAndSlowsWithTheError) {
  DriveLawOptions o;
  o.panOffsetDeg = 10.0;
  const DriveLaw law{o};
  const DriveDecision held = law.decide(at(10.0, 10.0 * kRadPerDeg));
  EXPECT_NEAR(held.w, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(held.v, 0.08);
  const DriveDecision left =
      law.decide(at(10.0, 20.0 * kRadPerDeg));  // feature further left: turn left
  EXPECT_GT(left.w, 0.0);
  EXPECT_LT(left.v, held.v);
  const DriveDecision right = law.decide(at(10.0, 0.0));
  EXPECT_LT(right.w, 0.0);
  EXPECT_NEAR(right.v, left.v, 1e-12);
  // Bounded by the band's turn rate.
  const DriveDecision big = law.decide(at(10.0, 30.0 * kRadPerDeg));
  EXPECT_LE(std::abs(big.w), o.bands[0].maxTurnRate + 1e-12);
}

TEST(DriveLaw, TurnsInPlaceBeyondTheLimit) {
  const DriveLaw law{DriveLawOptions{}};
  const DriveDecision d = law.decide(at(10.0, -40.0 * kRadPerDeg));
  EXPECT_TRUE(d.turnInPlace);
  EXPECT_EQ(d.v, 0.0);
  EXPECT_LT(d.w, 0.0);
}

TEST(DriveLaw, StopsInsideTheStoppingDistanceWithItsMargin) {
  const DriveLaw law{DriveLawOptions{}};
  DriveInput in = at(2.05);
  EXPECT_FALSE(law.decide(in).stop);
  in.range = 1.98;  // under 2 m but not under 2 m less the 3 % margin (1.94 m)
  EXPECT_FALSE(law.decide(in).stop);
  in.range = 1.935;  // + 1 sigma (0.01) is still above 1.94 m
  EXPECT_FALSE(law.decide(in).stop);
  in.range = 1.92;
  const DriveDecision d = law.decide(in);
  EXPECT_TRUE(d.stop);
  EXPECT_EQ(d.v, 0.0);
  EXPECT_NE(d.reason.find("stopping distance"), std::string::npos) << d.reason;
}

TEST(DriveLaw, TiltCueVetoesAShortRangeItContradicts) {
  const DriveLaw law{DriveLawOptions{}};
  DriveInput in = at(1.8);
  in.tiltRange = 5.0;  // the depression says the feature is still far: a false stereo match
  DriveDecision d = law.decide(in);
  EXPECT_FALSE(d.stop);
  EXPECT_NE(d.reason.find("tilt cue"), std::string::npos) << d.reason;
  EXPECT_GT(d.v, 0.0);
  in.tiltRange = 2.2;  // agrees within the tolerance
  EXPECT_TRUE(law.decide(in).stop);
  DriveLawOptions off;
  off.tiltCue.enabled = false;
  in.tiltRange = 5.0;
  EXPECT_TRUE(DriveLaw{off}.decide(in).stop);
}

TEST(DriveLaw, PaperChecksTheStopOnlyAtRangeMeasurements) {
  const DriveLaw law{DriveLawOptions::paper()};
  DriveInput in = at(1.98);  // the paper stops on the range itself, no margin
  in.rangeFresh = false;
  EXPECT_FALSE(law.decide(in).stop);
  in.rangeFresh = true;
  EXPECT_TRUE(law.decide(in).stop);
}

TEST(RangeKeeper, PeriodMedianAndPrediction) {
  DriveLawOptions o;
  o.rangePeriod = 0.5;
  o.rangeMedian = 3;
  RangeKeeper k(o);
  EXPECT_TRUE(k.due(0.0));
  EXPECT_FALSE(k.have());
  EXPECT_TRUE(std::isnan(k.current(0.0)));
  k.add(RangeSample{0.0, 8.0, 0.1, 0.0, -0.1});
  EXPECT_FALSE(k.due(0.3));
  EXPECT_TRUE(k.due(0.5));
  k.add(RangeSample{0.5, 12.0, 0.1, 0.04, -0.1});  // an outlier
  k.add(RangeSample{1.0, 7.92, 0.1, 0.08, -0.1});
  // Median of the three moved to the newest progress: 7.92, 11.96, 7.92 -> 7.92.
  EXPECT_NEAR(k.measured(), 7.92, 1e-9);
  // Predicted from the progress since the last measurement.
  EXPECT_NEAR(k.current(0.33), 7.92 - 0.25, 1e-9);
  o.predictRange = false;
  RangeKeeper p(o);
  p.add(RangeSample{0.0, 8.0, 0.1, 0.0, -0.1});
  EXPECT_NEAR(p.current(1.0), 8.0, 1e-12);
  EXPECT_EQ(k.count(), 3);
  k.missed(1.5);
  EXPECT_EQ(k.failures(), 1);
  EXPECT_FALSE(k.due(1.6));
}

TEST(RangeKeeper, TiltCueLearnsTheDropHeight) {
  const DriveLawOptions o;
  RangeKeeper k(o);
  EXPECT_TRUE(std::isnan(k.tiltRange(-0.5)));
  // A feature 1.0 m below the camera, seen from 10 m and 6 m.
  const double h = 1.0;
  k.add(RangeSample{0.0, 10.0, 0.1, 0.0, -std::asin(h / 10.0)});
  k.add(RangeSample{1.0, 6.0, 0.1, 4.0, -std::asin(h / 6.0)});
  EXPECT_NEAR(k.dropHeight(), h, 1e-9);
  // Short ranges do not train it.
  k.add(RangeSample{2.0, 1.5, 0.1, 8.5, -std::asin(0.2)});
  EXPECT_NEAR(k.dropHeight(), h, 1e-9);
  EXPECT_NEAR(k.tiltRange(-std::asin(h / 2.0)), 2.0, 1e-9);
  EXPECT_TRUE(std::isinf(k.tiltRange(0.01)));  // looking up at a feature below: contradiction
}

TEST(DriveLaw, OptionsValidate) {
  EXPECT_NO_THROW(DriveLawOptions{}.validate());
  EXPECT_NO_THROW(DriveLawOptions::paper().validate());
  DriveLawOptions o;
  o.bands = {{3.0, 0.05, 0.1}};
  try {
    o.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("min_range 0"), std::string::npos) << e.what();
  }
  o = DriveLawOptions{};
  o.stopDistance = -1.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = DriveLawOptions{};
  o.rangeMedian = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

}  // namespace
}  // namespace vsr::control
