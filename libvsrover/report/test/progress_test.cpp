// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/progress.h"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

using Clock = Progress::Clock;
using std::chrono::microseconds;

// A clock the test moves by hand.
struct FakeClock {
  Clock::time_point t{};
  std::function<Clock::time_point()> fn() {
    return [this] { return t; };
  }
};

long count(const std::string& s, char c) {
  return std::count(s.begin(), s.end(), c);
}

ProgressOptions plain(std::ostream& out, FakeClock& clock) {
  ProgressOptions o;
  o.mode = ProgressOptions::Mode::kPlain;
  o.out = &out;
  o.clock = clock.fn();
  return o;
}

TEST(Progress, PlainModePrintsALinePerTenPercent) {
  std::ostringstream out;
  FakeClock clock;
  {
    Progress p("simulating", 100, plain(out, clock));
    EXPECT_EQ(p.mode(), ProgressOptions::Mode::kPlain);
    for (int i = 1; i <= 100; ++i) {
      clock.t += std::chrono::milliseconds(100);
      p.update(static_cast<std::uint64_t>(i));
    }
    EXPECT_EQ(count(out.str(), '\n'), 10) << out.str();
    p.finish();
  }
  const std::string s = out.str();
  EXPECT_EQ(count(s, '\n'), 11) << s;  // + the final line (the destructor adds nothing)
  EXPECT_NE(s.find("simulating:  50% (50/100)"), std::string::npos) << s;
  EXPECT_NE(s.find("10/s"), std::string::npos) << s;  // 100 ms per unit
  EXPECT_NE(s.find("ETA 5.0s"), std::string::npos) << s;
  EXPECT_NE(s.find("simulating: done 100 in 10.0s"), std::string::npos) << s;
}

TEST(Progress, PlainModeJumpsPrintOneLineEach) {
  std::ostringstream out;
  FakeClock clock;
  Progress p("x", 1000, plain(out, clock));
  p.update(0);
  p.update(9);     // below 10%
  p.update(550);   // crosses 10 .. 50%: one line
  p.update(560);   // same bucket
  p.update(1000);  // crosses to 100%: one line
  p.update(1000);
  EXPECT_EQ(count(out.str(), '\n'), 2) << out.str();
  p.finish();
  p.finish();  // idempotent
  EXPECT_EQ(count(out.str(), '\n'), 3) << out.str();
  // With a total, plain mode reads the clock only when a line is due.
  EXPECT_LE(p.clockReads(), 4U);
}

TEST(Progress, PlainStepAndCounterMode) {
  std::ostringstream out;
  FakeClock clock;
  ProgressOptions o = plain(out, clock);
  o.plainPercentStep = 25;
  {
    Progress p("q", 8, o);
    for (std::uint64_t i = 1; i <= 8; ++i) p.update(i);
  }
  EXPECT_EQ(count(out.str(), '\n'), 4 + 1) << out.str();

  std::ostringstream counter;
  ProgressOptions c = plain(counter, clock);
  c.plainSeconds = 10.0;
  {
    Progress p("frames", 0, c);
    for (int i = 0; i < 35000; ++i) {  // 35 s of work at 1 ms per unit
      clock.t += microseconds(1000);
      p.add();
    }
    EXPECT_EQ(count(counter.str(), '\n'), 3) << counter.str();
  }
  EXPECT_NE(counter.str().find("frames: 30000 done, 1000/s, 30.0s"), std::string::npos)
      << counter.str();
  EXPECT_NE(counter.str().find("frames: done 35000 in 35.0s"), std::string::npos) << counter.str();
}

TEST(Progress, TtyModeRedrawsAboutTenTimesASecondAndStaysCheap) {
  std::ostringstream out;
  FakeClock clock;
  ProgressOptions o;
  o.mode = ProgressOptions::Mode::kTty;
  o.out = &out;
  o.clock = clock.fn();
  const std::uint64_t n = 1'000'000;  // one second of work at 1 us per unit
  Progress p("hot loop", n, o);
  for (std::uint64_t i = 1; i <= n; ++i) {
    clock.t += microseconds(1);
    p.update(i);
  }
  const long redraws = count(out.str(), '\r');
  EXPECT_GE(redraws, 8) << out.str();
  EXPECT_LE(redraws, 12) << out.str();
  EXPECT_EQ(count(out.str(), '\n'), 0);
  EXPECT_LT(p.clockReads(), n / 500) << "update() reads the clock too often";
  EXPECT_NE(out.str().find("] "), std::string::npos);
  p.finish();
  EXPECT_EQ(count(out.str(), '\n'), 1);
  EXPECT_NE(out.str().find("hot loop: done 1000000 in 1.0s"), std::string::npos) << out.str();

  // The stride shrinks again when the work slows down (here 100x): redraws go on at ~10/s.
  std::ostringstream slowOut;
  ProgressOptions s = o;
  s.out = &slowOut;
  Progress q("slow", 0, s);
  for (int i = 0; i < 20000; ++i) {
    clock.t += microseconds(1);
    q.add();
  }
  const long before = count(slowOut.str(), '\r');
  for (int i = 0; i < 20000; ++i) {  // 2 s of slow work
    clock.t += microseconds(100);
    q.add();
  }
  EXPECT_GE(count(slowOut.str(), '\r') - before, 10) << slowOut.str();
  EXPECT_LE(count(slowOut.str(), '\r') - before, 21) << slowOut.str();
}

TEST(Progress, QuietPrintsNothingAndNeverReadsTheClock) {
  std::ostringstream out;
  FakeClock clock;
  ProgressOptions o = plain(out, clock);
  o.quiet = true;
  {
    Progress p("quiet", 10, o);
    for (std::uint64_t i = 0; i <= 10; ++i) p.update(i);
    p.finish();
    EXPECT_EQ(p.clockReads(), 0U);
  }
  EXPECT_TRUE(out.str().empty());
}

TEST(Progress, RejectsBadOptions) {
  ProgressOptions o;
  o.plainPercentStep = 0;
  EXPECT_THROW(Progress("x", 1, o), InvalidArgument);
  o = ProgressOptions{};
  o.redrawSeconds = 0.0;
  EXPECT_THROW(Progress("x", 1, o), InvalidArgument);
  o = ProgressOptions{};
  o.barWidth = -1;
  EXPECT_THROW(Progress("x", 1, o), InvalidArgument);
}

}  // namespace
}  // namespace vsr::report
