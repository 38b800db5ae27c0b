// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-servo across processes, started here one by one (vsr-world --lockstep, vsr-drive,
// vsr-pantilt, vsr-camera --backend world, vsr-servo --use-sim-time) and ended by pid:
//  - its run-time parameters: malformed, unknown and out-of-range sets are refused with the
//    field named and change nothing; a valid set is echoed; none is applied mid-approach;
//  - kill -9 of vsr-servo mid-traverse: vsr-drive stops the base within twice its command
//    deadline (measured on the wall clock from the kill to the drive's stopped state), the
//    simulated base comes to rest, and it does not move while the restarted servo is idle (it
//    refuses the latched designation from before its start) until a fresh designation.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "harness.h"
#include "rover_set.h"

#include "vsrover/transport/parameters.h"
#include "vsrover/transport/servo_messages.h"

namespace vsr::servotest {
namespace {

using ddstest::Clock;
using ddstest::ns;
using ddstest::Process;
using ddstest::since;
using ddstest::sleepFor;
namespace fs = std::filesystem;
namespace tr = vsr::transport;

constexpr double kDriveDeadline = 0.3;  // vsr-drive's command timeout and requested deadline

TEST(ServoProcess, ParametersAndKillNineMidTraverse) {
  const sim::Scenario scenario = sim::loadScenario(scenarioFile("ledge_8m.yaml"));
  const fs::path calib = ddstest::logDir() / "fault_calibration.yaml";
  calibrationFor(scenario).save(calib);
  const fs::path devices = ddstest::logDir() / "devices.yaml";
  {
    std::ofstream f(devices);
    f << "drive: {state_period: 0.005}\npantilt: {state_period: 0.005}\n";
  }
  const std::string worldNs = ns() + "/sim";
  Process world("vsr-world", VSR_WORLD_EXE,
                {scenarioFile("ledge_8m.yaml"), "--namespace", worldNs, "--public-namespace", ns(),
                 "--lockstep"},
                false);
  transport::Participant p(ddstest::domainOptions());
  Watch w(p, worldNs);
  ASSERT_TRUE(w.until([&] { return w.haveTruth; }, 30.0)) << "vsr-world did not start";
  const std::vector<std::string> backend{"--backend", "world",    "--world-namespace",
                                         worldNs,     "--config", devices.string()};
  Process drive("vsr-drive", VSR_DRIVE_EXE, backend);
  Process head("vsr-pantilt", VSR_PANTILT_EXE, backend);
  Process camera("vsr-camera", VSR_CAMERA_EXE,
                 {"--backend", "world", "--world-namespace", worldNs});
  const std::vector<std::string> servoArgs{"--calib", calib.string(), "--use-sim-time"};
  auto servo = std::make_unique<Process>("vsr-servo", VSR_SERVO_EXE, servoArgs);
  ASSERT_TRUE(w.until([&] { return w.haveStatus && w.designationReaders() > 0; }, 60.0))
      << "vsr-servo did not come up";

  // Parameters: the start-up answer, then refused and accepted sets.
  tr::ParameterClient params(p, ns(), "servo");
  const std::optional<tr::ParameterAnswer> initial = params.latest(10.0);
  ASSERT_TRUE(initial.has_value());
  EXPECT_TRUE(initial->accepted);
  EXPECT_NE(initial->effectiveYaml.find("stop_distance: 2"), std::string::npos)
      << initial->effectiveYaml;
  struct Bad {
    const char* yaml;
    const char* named;
  };
  for (const Bad& b :
       {Bad{"drive: [", "revision"}, Bad{"bogus: 1", "bogus"},
        Bad{"drive: {stop_distance: -1}", "stop_distance"}, Bad{"period: 100", "period"}}) {
    const std::optional<tr::ParameterAnswer> a = params.set(b.yaml, 10.0);
    ASSERT_TRUE(a.has_value()) << b.yaml;
    EXPECT_FALSE(a->accepted) << b.yaml;
    EXPECT_NE(a->message.find(b.named), std::string::npos) << b.yaml << ": " << a->message;
    EXPECT_EQ(a->effectiveYaml, initial->effectiveYaml) << b.yaml;
  }
  const std::optional<tr::ParameterAnswer> good = params.set("drive: {stop_distance: 2.2}", 10.0);
  ASSERT_TRUE(good.has_value());
  EXPECT_TRUE(good->accepted) << good->message;
  EXPECT_NE(good->effectiveYaml.find("stop_distance: 2.2"), std::string::npos)
      << good->effectiveYaml;
  EXPECT_TRUE(w.until([&] { return w.status.parametersRevision == good->revision; }, 10.0));

  // Designate the ledge and let the rover get going.
  w.designate(1);
  ASSERT_TRUE(w.until(
      [&] {
        return w.status.designationId == 1 && w.status.state == "approaching" && w.truth.v > 0.04 &&
               w.truth.odometer > 0.3;
      },
      120.0))
      << "state " << w.status.state << ": " << w.status.message;
  const std::optional<tr::ParameterAnswer> busy = params.set("drive: {stop_distance: 3}", 10.0);
  ASSERT_TRUE(busy.has_value());
  EXPECT_FALSE(busy->accepted);
  EXPECT_NE(busy->message.find("cancel it first"), std::string::npos) << busy->message;
  ASSERT_FALSE(w.drive.base.stopped) << w.drive.base.stopReason;

  // kill -9 mid-traverse.
  const double simAtKill = w.truth.time;
  const double odoAtKill = w.truth.odometer;
  const auto killed = Clock::now();
  servo->kill9();
  ASSERT_TRUE(w.until([&] { return w.stoppedAt > killed; }, 5.0)) << "vsr-drive did not stop";
  const double stopDelay = std::chrono::duration<double>(w.stoppedAt - killed).count();
  ASSERT_TRUE(w.until([&] { return w.truth.v == 0.0 && w.truth.w == 0.0; }, 10.0))
      << "the simulated base did not come to rest";
  const double restWall = since(killed);
  const double restSim = w.truth.time - simAtKill;
  const double coasted = w.truth.odometer - odoAtKill;
  std::printf(
      "vsr-servo killed at %.2f m driven: vsr-drive stopped %.3f s later (bound %.1f s, "
      "reason '%s'); the simulated base was at rest %.2f s later (%.2f simulated s, "
      "%.3f m further)\n",
      odoAtKill, stopDelay, 2 * kDriveDeadline, w.stopReason.c_str(), restWall, restSim, coasted);
  EXPECT_LT(stopDelay, 2 * kDriveDeadline);
  EXPECT_TRUE(ddstest::silenceStop(w.stopReason)) << w.stopReason;
  EXPECT_LT(coasted, 0.1);

  // Restarted: idle, the old (latched) designation refused, the base still.
  const double odoAtRest = w.truth.odometer;
  w.haveStatus = false;
  servo = std::make_unique<Process>("vsr-servo", VSR_SERVO_EXE, servoArgs);
  ASSERT_TRUE(w.until(
      [&] {
        return w.haveStatus && w.status.message.find("designation 1 refused") != std::string::npos;
      },
      60.0))
      << "restarted vsr-servo: state " << w.status.state << ": " << w.status.message;
  EXPECT_EQ(w.status.state, "idle");
  EXPECT_NE(w.status.message.find("not resumed"), std::string::npos) << w.status.message;
  const long moving = w.movingStates;
  const double simAtRestart = w.truth.time;
  const auto watchStart = Clock::now();
  while (since(watchStart) < 3.0) {
    w.poll();
    EXPECT_EQ(w.status.vCommand, 0.0);
    sleepFor(0.01);
  }
  EXPECT_EQ(w.movingStates, moving) << "vsr-drive moved without a fresh designation";
  EXPECT_TRUE(w.drive.base.stopped);
  EXPECT_LT(std::abs(w.truth.odometer - odoAtRest), 1e-3);
  EXPECT_GT(w.truth.time - simAtRestart, 1.0);  // the world went on meanwhile
  std::printf("restarted vsr-servo idle for %.1f simulated s: the base moved %.4f m\n",
              w.truth.time - simAtRestart, w.truth.odometer - odoAtRest);

  // A fresh designation: the restarted servo drives again.
  w.designate(2);
  ASSERT_TRUE(w.until([&] { return w.truth.odometer > odoAtRest + 0.05; }, 120.0))
      << "state " << w.status.state << ": " << w.status.message;
  EXPECT_EQ(w.status.designationId, 2U);
  EXPECT_FALSE(w.drive.base.stopped);
}

}  // namespace
}  // namespace vsr::servotest
