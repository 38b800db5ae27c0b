// SPDX-License-Identifier: GPL-2.0-or-later
// RunOptions::validate(): every time and goal of a closed-loop run is checked before the run
// calibrates or simulates anything.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/simrover/closed_loop.h"

namespace vsr::simrover {
namespace {

std::string runOptionsRefusal(const RunOptions& o) {
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return {};
}

TEST(RunOptions, DefaultsAreValid) {
  EXPECT_NO_THROW(RunOptions{}.validate());
}

TEST(RunOptions, NonFiniteAndNegativeTimesAreRefusedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RunOptions o;
  o.maxTime = nan;
  EXPECT_EQ(runOptionsRefusal(o), "run option max_time = nan s is outside 0 .. 1e+06 s");
  o.maxTime = -5.0;
  EXPECT_EQ(runOptionsRefusal(o), "run option max_time = -5 s is outside 0 .. 1e+06 s");
  o.maxTime = 1e308;  // printed short, not as 309 digits
  EXPECT_EQ(runOptionsRefusal(o), "run option max_time = 1e+308 s is outside 0 .. 1e+06 s");
  o = RunOptions{};
  o.settleTime = std::numeric_limits<double>::infinity();
  EXPECT_NE(runOptionsRefusal(o).find("settle_time = inf s"), std::string::npos) << runOptionsRefusal(o);
  o = RunOptions{};
  o.hideTargetFor = -1.0;
  EXPECT_NE(runOptionsRefusal(o).find("hide_target_for = -1 s"), std::string::npos) << runOptionsRefusal(o);
  o = RunOptions{};
  o.goalRange = 0.0;
  EXPECT_NE(runOptionsRefusal(o).find("goal_range = 0 m"), std::string::npos) << runOptionsRefusal(o);
}

}  // namespace
}  // namespace vsr::simrover
