// SPDX-License-Identifier: GPL-2.0-or-later
// Faults of the whole loop across processes (rover_set.h: vsr-world --lockstep, vsr-drive,
// vsr-pantilt, vsr-camera, vsr-servo on ledge_8m, the paper's 8.5 m), mid-traverse:
//  - camera frames dropped (every 2nd, vsr-camera's run-time drill): the servo goes on;
//    frames delayed by 1 s (stale on arrival) and the camera process stalled (SIGSTOP, then
//    SIGCONT: it sends what it had buffered first): the servo uses no stale image, the base
//    stops and stays stopped and the head holds; when fresh frames come again the approach
//    continues, to arrival;
//  - the pan-tilt process killed (-9) and restarted: the head holds while it is gone, follows
//    the servo again once back, and the approach goes on to arrival;
//  - duplicate and late messages: a designation repeated with the same id is ignored, one
//    stamped long ago and one outside the image are refused, late drive commands from another
//    writer are dropped by vsr-drive; none of them disturbs the approach.
// The waits are generous and bounded; what the faults cost (stop delays, distances, counts) is
// printed, not asserted against the clock.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <signal.h>

#include <gtest/gtest.h>

#include "harness.h"
#include "rover_set.h"

#include "vsrover/core/units.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/parameters.h"

namespace vsr::servotest {
namespace {

using ddstest::Clock;
using ddstest::since;
namespace tr = vsr::transport;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Waits (bounded) until the rover arrives at the ledge; expects it within the goal range.
void expectArrival(RoverSet& set, std::uint32_t id) {
  Watch& w = set.watch;
  ASSERT_TRUE(
      w.until([&] { return w.status.state == "arrived" || w.status.state == "aborted"; }, 300.0))
      << "state " << w.status.state << ": " << w.status.message;
  EXPECT_EQ(w.status.state, "arrived") << w.status.message;
  EXPECT_EQ(w.status.designationId, id);
  w.watchFor(0.5);
  std::printf("arrived: true range %.2f m after %.2f m driven\n", w.truth.range, w.truth.odometer);
  EXPECT_LT(w.truth.range, 2.0);
  EXPECT_GT(w.truth.range, 1.5);
}

// A stretch during which the base must stay stopped and the head hold (no stale image
// steers), from the drive's stop on: what moved, and whether the servo answered a frame.
struct Hold {
  long movingStates = 0;
  double odometer = 0.0;
  double panDeg = 0.0;  ///< Largest pan change in the stretch (after the head's rate timeout).
  double tiltDeg = 0.0;
  long answers = 0;  ///< Frames the servo used in the stretch.
};

Hold holdFor(Watch& w, double seconds) {
  // The simulated base decelerates to rest (it has acceleration limits); the head's rate
  // timeout (0.3 s) runs out.
  EXPECT_TRUE(w.until([&] { return w.truth.v == 0.0 && w.truth.w == 0.0; }, 30.0))
      << "the simulated base did not come to rest";
  w.watchFor(0.5);
  Hold h;
  const long moving = w.movingStates;
  const long answers = w.answers;
  const double odo = w.truth.odometer;
  const double pan = w.truth.pan;
  const double tilt = w.truth.tilt;
  w.watchFor(seconds, [&] {
    h.panDeg = std::max(h.panDeg, std::abs(w.truth.pan - pan) * kDegPerRad);
    h.tiltDeg = std::max(h.tiltDeg, std::abs(w.truth.tilt - tilt) * kDegPerRad);
  });
  h.movingStates = w.movingStates - moving;
  h.answers = w.answers - answers;
  h.odometer = w.truth.odometer - odo;
  return h;
}

void expectHeld(const Hold& h, const char* what) {
  EXPECT_EQ(h.movingStates, 0) << what << ": vsr-drive moved";
  EXPECT_LT(h.odometer, 1e-3) << what;
  EXPECT_LT(h.panDeg, 0.2) << what << ": the head did not hold";
  EXPECT_LT(h.tiltDeg, 0.2) << what << ": the head did not hold";
  EXPECT_EQ(h.answers, 0) << what << ": the servo used a frame";
}

// After a camera fault ends: the approach continues (the base moves on, frames are used).
void expectContinues(RoverSet& set, const char* what) {
  Watch& w = set.watch;
  const double odo = w.truth.odometer;
  const long answers = w.answers;
  const auto t0 = Clock::now();
  ASSERT_TRUE(
      w.until([&] { return w.truth.odometer > odo + 0.05 && w.answers > answers + 5; }, 120.0))
      << what << ": the approach did not continue; state " << w.status.state << ": "
      << w.status.message;
  std::printf("%s: the approach continued %.2f s later (%s)\n", what, since(t0),
              w.status.state.c_str());
  EXPECT_EQ(w.status.state, "approaching") << w.status.message;
}

TEST(ServoFaults, CameraFramesDroppedDelayedAndStalled) {
  RoverSet set;
  ASSERT_NO_FATAL_FAILURE(set.start());
  Watch& w = set.watch;
  ASSERT_NO_FATAL_FAILURE(set.designateAndGetGoing(1));
  tr::ParameterClient camera(set.participant, ddstest::ns(), "camera");
  ASSERT_TRUE(camera.latest(10.0).has_value()) << "vsr-camera has no parameters";

  // Every second frame dropped for 3 simulated seconds: the servo goes on with the others.
  {
    const std::optional<tr::ParameterAnswer> a = camera.set("drop_every: 2", 10.0);
    ASSERT_TRUE(a.has_value());
    ASSERT_TRUE(a->accepted) << a->message;
    const double t0 = w.truth.time;
    const double odo = w.truth.odometer;
    const std::uint64_t frame0 = w.truth.frame;
    const long answers = w.answers;
    ASSERT_TRUE(w.until([&] { return w.truth.time > t0 + 3.0; }, 120.0));
    const std::uint64_t rendered = w.truth.frame - frame0;
    std::printf(
        "every 2nd frame dropped: %ld of %llu frames used in %.1f simulated s, %.3f m "
        "driven, state %s\n",
        w.answers - answers, static_cast<unsigned long long>(rendered), w.truth.time - t0,
        w.truth.odometer - odo, w.status.state.c_str());
    EXPECT_EQ(w.status.state, "approaching") << w.status.message;
    EXPECT_GT(w.truth.odometer, odo + 0.05);
    EXPECT_GT(w.answers - answers, 0);
    EXPECT_LT(w.answers - answers, static_cast<long>(rendered)) << "no frame was dropped";
    const std::optional<tr::ParameterAnswer> b = camera.set("drop_every: 0", 10.0);
    ASSERT_TRUE(b.has_value() && b->accepted);
  }

  // Frames 1 s late: every one is stale on arrival. The base stops and stays stopped, the
  // head holds, no stale frame is used; then frames come on time and the approach continues.
  {
    const auto drillAt = Clock::now();
    const double simAt = w.truth.time;
    const double odoAt = w.truth.odometer;
    const std::optional<tr::ParameterAnswer> a = camera.set("delay: 1.0", 10.0);
    ASSERT_TRUE(a.has_value());
    ASSERT_TRUE(a->accepted) << a->message;
    ASSERT_TRUE(w.until([&] { return w.drive.base.stopped && w.stoppedAt > drillAt; }, 30.0))
        << "vsr-drive did not stop on stale frames: " << w.status.state << ": " << w.status.message;
    std::printf(
        "frames delayed 1 s: vsr-drive stopped %.2f s after the drill began ('%s'), "
        "%.3f m and %.2f simulated s later\n",
        seconds(w.stoppedAt - drillAt), w.stopReason.c_str(), w.truth.odometer - odoAt,
        w.truth.time - simAt);
    const Hold h = holdFor(w, 3.0);
    std::printf("  while delayed: moved %.4f m, pan %.3f deg, tilt %.3f deg, %ld frames used\n",
                h.odometer, h.panDeg, h.tiltDeg, h.answers);
    expectHeld(h, "frames delayed");
    EXPECT_NE(set.servo->stderrText().find("stale frame(s) dropped"), std::string::npos);
    const std::optional<tr::ParameterAnswer> b = camera.set("delay: 0", 10.0);
    ASSERT_TRUE(b.has_value() && b->accepted);
    ASSERT_NO_FATAL_FAILURE(expectContinues(set, "frames on time again"));
  }

  // The camera process stalls (SIGSTOP) for 2 s and resumes (SIGCONT) with the frame it had.
  {
    const auto stallAt = Clock::now();
    const double odoAt = w.truth.odometer;
    ASSERT_EQ(::kill(set.camera->pid(), SIGSTOP), 0);
    const bool stopped =
        w.until([&] { return w.drive.base.stopped && w.stoppedAt > stallAt; }, 30.0);
    Hold h;
    if (stopped) {
      std::printf("camera stalled: vsr-drive stopped %.2f s later ('%s'), %.3f m on\n",
                  seconds(w.stoppedAt - stallAt), w.stopReason.c_str(), w.truth.odometer - odoAt);
      h = holdFor(w, 2.0);
    }
    ASSERT_EQ(::kill(set.camera->pid(), SIGCONT), 0);
    ASSERT_TRUE(stopped) << "vsr-drive did not stop while the camera stalled";
    std::printf("  while stalled: moved %.4f m, pan %.3f deg, tilt %.3f deg, %ld frames used\n",
                h.odometer, h.panDeg, h.tiltDeg, h.answers);
    expectHeld(h, "camera stalled");
    ASSERT_NO_FATAL_FAILURE(expectContinues(set, "camera resumed"));
  }
  ASSERT_NO_FATAL_FAILURE(expectArrival(set, 1));
}

TEST(ServoFaults, PanTiltRestartedDuplicateAndLateMessages) {
  RoverSet set;
  ASSERT_NO_FATAL_FAILURE(set.start());
  Watch& w = set.watch;
  ASSERT_NO_FATAL_FAILURE(set.designateAndGetGoing(1));

  // vsr-pantilt killed mid-traverse and restarted 2 s later.
  {
    ASSERT_FALSE(w.drive.base.stopped);
    const auto killed = Clock::now();
    set.head->kill9();
    w.watchFor(0.5);  // vsr-pantilt's commands to the world's head lapse
    const double pan = w.truth.pan;
    const double tilt = w.truth.tilt;
    double panDrift = 0.0, tiltDrift = 0.0;
    w.watchFor(1.5, [&] {
      panDrift = std::max(panDrift, std::abs(w.truth.pan - pan) * kDegPerRad);
      tiltDrift = std::max(tiltDrift, std::abs(w.truth.tilt - tilt) * kDegPerRad);
    });
    std::printf("vsr-pantilt killed: the head held (pan moved %.3f deg, tilt %.3f deg), servo %s\n",
                panDrift, tiltDrift, w.status.state.c_str());
    EXPECT_LT(panDrift, 0.2);
    EXPECT_LT(tiltDrift, 0.2);
    EXPECT_TRUE(set.servo->running()) << "vsr-servo died with the pan-tilt";
    set.startHead();
    const auto restarted = Clock::now();
    // Back: the head follows the servo's commands again.
    const double panBack = w.truth.pan;
    ASSERT_TRUE(w.until([&] { return std::abs(w.truth.pan - panBack) * kDegPerRad > 0.05; }, 60.0))
        << "the head did not move again after vsr-pantilt restarted";
    std::printf(
        "vsr-pantilt restarted %.2f s after the kill; the head moved again %.2f s later; "
        "servo %s\n",
        seconds(restarted - killed), since(restarted), w.status.state.c_str());
    EXPECT_NE(w.status.state, "aborted") << w.status.message;
    // Under way again before the next drill.
    ASSERT_TRUE(w.until([&] { return !w.drive.base.stopped && w.truth.v > 0.04; }, 60.0))
        << w.status.state << ": " << w.status.message;
  }
  // Late drive commands from another writer (zero Twists stamped 1 s ago): vsr-drive drops
  // those it takes; the base never stops for them. vsr-drive's command reader keeps the last
  // sample only (the freshest command wins), so a servo command that lands before vsr-drive
  // takes a rogue one replaces it unseen: on a loaded machine 1 of 10 was replaced. Hence
  // "at least 8 of 10" below, not "all 10".
  {
    tr::Topic<tr::TwistMsg> cmd(set.participant, tr::topicName(ddstest::ns(), tr::topic::kCmdVel));
    tr::Writer<tr::TwistMsg> rogue(set.participant, cmd, tr::commandWriterQos(0.3));
    ASSERT_TRUE(rogue.waitForReaders(1, 10.0));
    w.watchFor(0.2);
    const std::uint32_t dropped = w.drive.dropped;
    const long stops = w.stops;
    const tr::TwistMsg zero{};
    for (int k = 0; k < 10; ++k) {
      rogue.writeAt(zero, dds_time() - DDS_SECS(1));
      w.watchFor(0.02);
    }
    ASSERT_TRUE(w.until([&] { return w.drive.dropped >= dropped + 8; }, 10.0))
        << "dropped " << w.drive.dropped - dropped;
    w.watchFor(0.5);  // the rest, if they reached vsr-drive
    std::printf("10 late zero commands from another writer: %u dropped by vsr-drive, %ld stops\n",
                w.drive.dropped - dropped, w.stops - stops);
    EXPECT_EQ(w.stops, stops) << "a late command stopped the base: " << w.stopReason;
    EXPECT_FALSE(w.drive.base.stopped) << w.drive.base.stopReason;
  }

  // Duplicate, late and out-of-range designations: ignored or refused, the approach goes on.
  {
    const robot::ServoStatus before = w.status;
    robot::Designation dup;
    dup.id = 1;  // the one being served
    dup.action = robot::DesignationAction::kApproach;
    dup.time = w.truth.time;
    dup.u = 10.0;
    dup.v = 10.0;
    w.send(dup);
    EXPECT_TRUE(ddstest::eventually(
        [&] { return set.servo->stderrText().find("designation 1 ignored") != std::string::npos; },
        30.0))
        << "the repeated designation 1 was not reported as ignored";
    // An image 8 s old (the limit is 5 s) needs a traverse older than that: on a slow (e.g.
    // sanitizer) build the checks above may come sooner in simulated time.
    ASSERT_TRUE(w.until([&] { return w.truth.time > 9.5; }, 120.0))
        << "the traverse did not get 9.5 s old: t = " << w.truth.time;
    robot::Designation late = dup;
    late.id = 3;
    late.time = w.truth.time - 8.0;
    w.send(late);
    ASSERT_TRUE(w.until(
        [&] { return w.status.message.find("designation 3 refused") != std::string::npos; }, 30.0))
        << w.status.message;
    std::printf("late designation: %s\n", w.status.message.c_str());
    EXPECT_NE(w.status.message.find("max_designation_age"), std::string::npos) << w.status.message;
    robot::Designation outside = dup;
    outside.id = 4;
    outside.time = w.truth.time;
    outside.u = 1e5;
    w.send(outside);
    ASSERT_TRUE(w.until(
        [&] { return w.status.message.find("designation 4 refused") != std::string::npos; }, 30.0))
        << w.status.message;
    std::printf("designation outside the image: %s\n", w.status.message.c_str());
    EXPECT_NE(w.status.message.find("outside"), std::string::npos) << w.status.message;
    EXPECT_EQ(w.status.designationId, before.designationId);
    EXPECT_EQ(w.status.state, "approaching");
    EXPECT_LT(std::hypot(w.status.u - w.truth.targetU, w.status.v - w.truth.targetV), 15.0)
        << "the tracker left the target";
    EXPECT_FALSE(w.drive.base.stopped) << w.drive.base.stopReason;
  }

  ASSERT_NO_FATAL_FAILURE(expectArrival(set, 1));
}

}  // namespace
}  // namespace vsr::servotest
