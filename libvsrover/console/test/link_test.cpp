// SPDX-License-Identifier: GPL-2.0-or-later
// The operator's link: delay lines in simulated time and their options.
#include "vsrover/console/link.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::console {
namespace {

TEST(DelayLine, ReleasesEachItemOnceAfterItsDelayInOrder) {
  DelayLine<std::string> line(360.0);
  line.push(10.0, "designate");
  line.push(12.5, "drive");
  std::vector<std::string> out;
  std::vector<double> entered;
  auto take = [&](std::string s, double t) {
    out.push_back(std::move(s));
    entered.push_back(t);
  };
  EXPECT_EQ(line.release(369.9, take), 0);
  EXPECT_EQ(line.size(), 2U);
  EXPECT_EQ(line.release(370.0, take), 1);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0], "designate");
  EXPECT_DOUBLE_EQ(entered[0], 10.0);
  EXPECT_EQ(line.entries().front().due, 372.5);
  // A clock that went back (a restarted world) holds the rest until their time comes again.
  EXPECT_EQ(line.release(5.0, take), 0);
  EXPECT_EQ(line.release(1000.0, take), 1);
  EXPECT_EQ(out.back(), "drive");
  EXPECT_EQ(line.release(2000.0, take), 0);
  EXPECT_TRUE(line.empty());
}

TEST(DelayLine, ZeroDelayPassesAtOnce) {
  DelayLine<int> line;
  line.push(3.0, 7);
  int got = 0;
  EXPECT_EQ(line.release(3.0, [&](int v, double) { got = v; }), 1);
  EXPECT_EQ(got, 7);
}

TEST(LinkOptions, NamesTheBadDelay) {
  LinkOptions o;
  o.uplink = 360.0;
  o.downlink = 360.0;
  EXPECT_NO_THROW(o.validate());
  o.downlink = -1.0;
  try {
    o.validate();
    FAIL() << "a negative delay passed";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("downlink delay"), std::string::npos) << e.what();
  }
  o.downlink = 0.0;
  o.uplink = 1e5;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(LinkOptions, DesignationAgeLimitCoversTwoRoundTripsAndAMinute) {
  LinkOptions o;
  EXPECT_LT(o.designationAgeLimit(), 0.0);  // no delay: the servo's own limit
  o.uplink = 15.0;
  o.downlink = 15.0;
  EXPECT_DOUBLE_EQ(o.designationAgeLimit(), 120.0);
  o.uplink = o.downlink = 1800.0;
  EXPECT_DOUBLE_EQ(o.designationAgeLimit(), 3600.0);  // at most an hour
}

}  // namespace
}  // namespace vsr::console
