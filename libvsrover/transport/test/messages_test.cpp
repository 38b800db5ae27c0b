// SPDX-License-Identifier: GPL-2.0-or-later
// Conversions between messages and vsrover's value types.
#include "vsrover/transport/messages.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/transport/devices.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/servo_messages.h"

namespace vsr::transport {
namespace {

TEST(Time, RoundTripsAndKeepsNanosecInRange) {
  for (double t : {0.0, 1.5, 1700000000.123456789, -0.25, -3.75}) {
    const TimeMsg m = toTimeMsg(t);
    EXPECT_LT(m.nanosec, 1000000000U);
    EXPECT_NEAR(toSeconds(m), t, 1e-6 * (1.0 + std::abs(t) * 1e-9)) << t;
  }
  EXPECT_EQ(toTimeMsg(-0.25).sec, -1);
  EXPECT_EQ(toTimeMsg(-0.25).nanosec, 750000000U);
  EXPECT_EQ(toTimeMsg(2.9999999999).sec, 3);  // rounding carries into the seconds
  EXPECT_EQ(toTimeMsg(2.9999999999).nanosec, 0U);
  // Beyond the message's int32 seconds, or NaN: refused (the cast would be undefined).
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), 1e308, -1e308, 2147483648.0, -2147483649.0}) {
    EXPECT_THROW((void)toTimeMsg(bad), InvalidArgument) << bad;
  }
  EXPECT_GT(realtimeNow(), 1.6e9);
}

TEST(Image, ViewAndCopyRoundTrip) {
  GrayImage img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) img(x, y) = static_cast<std::uint8_t>(x * 31 + y * 7);
  ImageMsg msg{};
  viewImage(msg, img, 12.5, "camera_left");
  EXPECT_EQ(msg.width, 7U);
  EXPECT_EQ(msg.height, 5U);
  EXPECT_EQ(msg.step, 7U);
  EXPECT_STREQ(msg.encoding, "mono8");
  EXPECT_EQ(msg.data._buffer, img.data());  // no copy
  GrayImage out;
  EXPECT_EQ(copyImage(msg, out), "");
  ASSERT_EQ(out.size(), img.size());
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) EXPECT_EQ(out(x, y), img(x, y));
  // A padded row stride is honoured.
  std::vector<std::uint8_t> padded(10 * 5, 0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) padded[static_cast<std::size_t>(y * 10 + x)] = img(x, y);
  msg.step = 10;
  msg.data._buffer = padded.data();
  msg.data._length = 50;
  EXPECT_EQ(copyImage(msg, out), "");
  EXPECT_EQ(out(6, 4), img(6, 4));
  msg.data._length = 49;
  EXPECT_NE(copyImage(msg, out).find("does not fit"), std::string::npos);
  msg.encoding = const_cast<char*>("rgb8");
  EXPECT_EQ(copyImage(msg, out), "encoding 'rgb8' is not mono8");
}

TEST(CameraInfo, ModelRoundTripAndDisagreement) {
  const robot::CameraModel model{640, 480, 1282.0, 1041.0, 319.5, 239.5, 0.25};
  Owned<CameraInfoMsg> left;
  Owned<CameraInfoMsg> right;
  fillCameraInfo(left, model, false, 1.0, "camera_left");
  fillCameraInfo(right, model, true, 1.0, "camera_right");
  EXPECT_DOUBLE_EQ(right->p[3], -1282.0 * 0.25);
  EXPECT_DOUBLE_EQ(left->p[3], 0.0);
  EXPECT_STREQ(left->distortion_model, "plumb_bob");
  EXPECT_EQ(left->d._length, 5U);
  std::string why;
  const auto m = cameraModel(*left, *right, &why);
  ASSERT_TRUE(m) << why;
  EXPECT_EQ(m->width, 640);
  EXPECT_DOUBLE_EQ(m->px, 1282.0);
  EXPECT_DOUBLE_EQ(m->v0, 239.5);
  EXPECT_NEAR(m->baseline, 0.25, 1e-12);
  right->k[0] = 1300.0;
  EXPECT_FALSE(cameraModel(*left, *right, &why));
  EXPECT_NE(why.find("intrinsics differ"), std::string::npos);
  right->k[0] = 1282.0;
  right->p[3] = 0.0;
  EXPECT_FALSE(cameraModel(*left, *right, &why));
  EXPECT_NE(why.find("baseline"), std::string::npos);
}

TEST(JointState, HeadStateByNameInAnyOrder) {
  Owned<JointStateMsg> m;
  setSequence(m->name, {"tilt", "pan"});
  const double pos[2] = {-0.1, 0.7};
  const double vel[2] = {0.5, -0.2};
  setSequence(m->position, pos);
  setSequence(m->velocity, vel);
  m->header.stamp = toTimeMsg(3.0);
  const auto s = toHeadState(*m);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->pan, 0.7);
  EXPECT_DOUBLE_EQ(s->tilt, -0.1);
  EXPECT_DOUBLE_EQ(s->panRate, -0.2);
  EXPECT_DOUBLE_EQ(s->tiltRate, 0.5);
  EXPECT_DOUBLE_EQ(s->time, 3.0);
  setSequence(m->name, {"tilt", "yaw"});
  EXPECT_FALSE(toHeadState(*m));
}

TEST(Attitude, QuaternionConventions) {
  for (double roll : {-0.3, 0.0, 0.2}) {
    for (double pitch : {-0.25, 0.0, 0.4}) {
      double x, y, z, w, r, p;
      quaternionFromRollPitchYaw(roll, pitch, 0.7, x, y, z, w);
      EXPECT_NEAR(x * x + y * y + z * z + w * w, 1.0, 1e-12);
      rollPitchFromQuaternion(x, y, z, w, r, p);
      EXPECT_NEAR(r, roll, 1e-12);
      EXPECT_NEAR(p, pitch, 1e-12);
    }
  }
  // Nose up (positive pitch) is a negative rotation about +y (x forward, y left, z up).
  double x, y, z, w;
  quaternionFromRollPitchYaw(0.0, 0.1, 0.0, x, y, z, w);
  EXPECT_LT(y, 0.0);
}

TEST(ServoMessages, RoundTrip) {
  robot::Designation d{12.5, 7, robot::DesignationAction::kApproach, 321.25, 200.5, 1.5};
  Owned<DesignationMsg> dm;
  toMessage(d, dm);
  const robot::Designation back = fromMessage(*dm);
  EXPECT_EQ(back.id, 7U);
  EXPECT_EQ(back.action, robot::DesignationAction::kApproach);
  EXPECT_DOUBLE_EQ(back.u, 321.25);
  EXPECT_DOUBLE_EQ(back.stoppingDistance, 1.5);
  dm->action = 9;
  EXPECT_EQ(fromMessage(*dm).action, robot::DesignationAction::kCancel);
  robot::ServoStatus s;
  s.state = "approaching";
  s.range = 4.25;
  s.message = "refresh";
  Owned<ServoStatusMsg> sm;
  toMessage(s, sm);
  EXPECT_EQ(fromMessage(*sm).state, "approaching");
  EXPECT_DOUBLE_EQ(fromMessage(*sm).range, 4.25);
}

TEST(ServoMessages, ApproachTargetClicksWhereTheTruthShowsIt) {
  SimTruth t;
  t.time = 3.5;
  t.targetU = 301.25;
  t.targetV = 188.75;
  const robot::Designation d = approachTarget(t, 4);
  EXPECT_EQ(d.id, 4U);
  EXPECT_EQ(d.action, robot::DesignationAction::kApproach);
  EXPECT_DOUBLE_EQ(d.time, 3.5);
  EXPECT_DOUBLE_EQ(d.u, 301.25);
  EXPECT_DOUBLE_EQ(d.v, 188.75);
  EXPECT_DOUBLE_EQ(d.stoppingDistance, 0.0);
}

}  // namespace
}  // namespace vsr::transport
