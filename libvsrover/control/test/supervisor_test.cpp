// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/supervisor.h"

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::control {
namespace {

using S = SupervisorState;

struct Driver {
  Supervisor sup;
  double t = 0.0;
  long cycle = 0;
  explicit Driver(const SupervisorOptions& o = {}) : sup(o) {}
  S step(bool tracking, double err, bool range = true, bool stop = false) {
    SupervisorInput in;
    in.time = t;
    in.cycle = cycle++;
    in.tracking = tracking;
    in.lost = !tracking;
    in.gazeErrorPx = err;
    in.haveRange = range;
    in.stop = stop;
    in.stopReason = "range 1.9 m under the stopping distance";
    t += 0.1;
    return sup.update(in);
  }
};

TEST(Supervisor, NominalApproach) {
  Driver d;
  EXPECT_EQ(d.sup.state(), S::kIdle);
  EXPECT_EQ(d.step(true, 0.0), S::kIdle);  // nothing designated: nothing happens
  d.sup.designate(d.t, d.cycle, "feature designated");
  EXPECT_EQ(d.sup.state(), S::kDesignated);
  EXPECT_EQ(d.step(true, 20.0), S::kFixating);
  EXPECT_EQ(d.step(true, 20.0), S::kFixating);
  EXPECT_EQ(d.step(true, 3.0), S::kFixating);
  EXPECT_EQ(d.step(true, 3.0), S::kFixating);
  EXPECT_EQ(d.step(true, 3.0), S::kApproaching);   // three centred cycles
  EXPECT_EQ(d.step(true, 30.0), S::kApproaching);  // errors while driving do not matter
  EXPECT_EQ(d.step(true, 1.0, true, true), S::kArrived);
  EXPECT_TRUE(d.sup.finished());
  EXPECT_EQ(d.step(false, 99.0), S::kArrived);  // final
  const auto& log = d.sup.transitions();
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log[0].to, S::kDesignated);
  EXPECT_EQ(log[1].to, S::kFixating);
  EXPECT_EQ(log[2].to, S::kApproaching);
  EXPECT_EQ(log[3].to, S::kArrived);
  EXPECT_NE(log[3].reason.find("stopping distance"), std::string::npos);
  for (const Transition& tr : log) EXPECT_FALSE(tr.reason.empty());
  EXPECT_EQ(supervisorStateName(S::kReacquired), "reacquired");
}

TEST(Supervisor, WaitsForRangeAndTheApproachCommand) {
  SupervisorOptions o;
  o.autoApproach = false;
  Driver d(o);
  d.sup.designate(0.0, 0, "x");
  d.step(true, 0.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d.step(true, 0.0), S::kFixating);
  d.sup.approach(d.t, d.cycle);
  EXPECT_EQ(d.step(true, 0.0, false), S::kFixating);  // no range yet
  EXPECT_EQ(d.step(true, 0.0, true), S::kApproaching);
}

TEST(Supervisor, LossSearchAndReacquisition) {
  Driver d;
  d.sup.designate(0.0, 0, "x");
  d.step(true, 0.0);
  for (int i = 0; i < 3; ++i) d.step(true, 0.0);
  ASSERT_EQ(d.sup.state(), S::kApproaching);
  EXPECT_EQ(d.step(false, 0.0), S::kLost);
  EXPECT_EQ(d.sup.losses(), 1);
  EXPECT_EQ(d.step(false, 0.0), S::kSearching);
  EXPECT_EQ(d.step(false, 0.0), S::kSearching);
  EXPECT_EQ(d.step(true, 40.0), S::kReacquired);
  EXPECT_EQ(d.sup.reacquisitions(), 1);
  EXPECT_EQ(d.step(true, 40.0), S::kReacquired);  // not centred yet
  for (int i = 0; i < 2; ++i) EXPECT_EQ(d.step(true, 2.0), S::kReacquired);
  EXPECT_EQ(d.step(true, 2.0), S::kApproaching);
  const auto& log = d.sup.transitions();
  EXPECT_NE(log[3].reason.find("base stopped"), std::string::npos) << log[3].reason;
  EXPECT_NE(log[5].reason.find("re-acquired after"), std::string::npos) << log[5].reason;
}

TEST(Supervisor, SearchTimeoutAborts) {
  SupervisorOptions o;
  o.searchTimeout = 1.0;
  Driver d(o);
  d.sup.designate(0.0, 0, "x");
  d.step(true, 0.0);
  d.step(false, 0.0);
  d.step(false, 0.0);
  ASSERT_EQ(d.sup.state(), S::kSearching);
  const double start = d.t - 0.1;
  while (d.sup.state() == S::kSearching && d.t < 10.0) d.step(false, 0.0);
  EXPECT_EQ(d.sup.state(), S::kAborted);
  const double after = d.sup.transitions().back().time - start;
  EXPECT_GT(after, 0.95);
  EXPECT_LT(after, 1.25);
  EXPECT_NE(d.sup.transitions().back().reason.find("search found nothing"), std::string::npos);
}

TEST(Supervisor, TooManyLossesAbort) {
  SupervisorOptions o;
  o.maxLosses = 2;
  Driver d(o);
  d.sup.designate(0.0, 0, "x");
  d.step(true, 0.0);
  for (int k = 0; k < 3; ++k) {
    d.step(false, 0.0);  // lost (or aborted the third time)
    if (d.sup.state() == S::kAborted) break;
    d.step(true, 0.0);  // re-acquired at once
    for (int i = 0; i < 3; ++i) d.step(true, 0.0);
  }
  EXPECT_EQ(d.sup.state(), S::kAborted);
  EXPECT_EQ(d.sup.losses(), 3);
}

TEST(Supervisor, FixationTimeoutTimeLimitRefusalAndAbort) {
  SupervisorOptions o;
  o.fixateTimeout = 0.5;
  Driver d(o);
  d.sup.designate(0.0, 0, "x");
  d.step(true, 50.0);
  while (d.sup.state() == S::kFixating && d.t < 5.0) d.step(true, 50.0);
  EXPECT_EQ(d.sup.state(), S::kAborted);
  EXPECT_NE(d.sup.transitions().back().reason.find("not fixated"), std::string::npos);

  SupervisorOptions o2;
  o2.maxTime = 1.0;
  Driver e(o2);
  e.sup.designate(0.0, 0, "x");
  while (!e.sup.finished() && e.t < 5.0) e.step(true, 50.0, false);
  EXPECT_EQ(e.sup.state(), S::kAborted);
  EXPECT_NE(e.sup.transitions().back().reason.find("time limit"), std::string::npos);

  Supervisor f;
  f.refuse(0.0, 0, "too little texture");
  EXPECT_EQ(f.state(), S::kAborted);
  EXPECT_NE(f.transitions().back().reason.find("too little texture"), std::string::npos);

  Supervisor g;
  g.designate(0.0, 0, "x");
  g.abort(1.0, 3, "operator");
  EXPECT_EQ(g.state(), S::kAborted);
  g.abort(2.0, 4, "again");
  EXPECT_EQ(g.transitions().size(), 2u);  // no-op when final
}

TEST(Supervisor, OptionsValidate) {
  SupervisorOptions o;
  o.fixateCycles = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  EXPECT_THROW(Supervisor{o}, InvalidArgument);
}

}  // namespace
}  // namespace vsr::control
