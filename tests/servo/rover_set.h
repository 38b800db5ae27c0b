// SPDX-License-Identifier: GPL-2.0-or-later
// The whole rover across processes for the servo's multi-process tests: vsr-world --lockstep,
// vsr-drive, vsr-pantilt, vsr-camera (--backend world) and vsr-servo --use-sim-time, started
// here one by one with posix_spawn (tests/dds/harness.h: random domain, own namespace) and ended
// by pid; and Watch, what a test observes of them (the world's truth, the servo's status, every
// drive state) on the wall clock.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness.h"
#include "scenario_calibration.h"

#include "vsrover/transport/servo_messages.h"

namespace vsr::servotest {

using simtest::calibrationFor;
using simtest::scenarioFile;

/// The world's truth, the servo's status and the drive's states as they arrive (wall clock).
class Watch {
 public:
  using Clock = ddstest::Clock;
  Watch(const transport::Participant& p, const std::string& worldNs)
      : truthTopic_(p, transport::topicName(worldNs, transport::topic::kTruth)),
        statusTopic_(p, transport::topicName(ddstest::ns(), transport::topic::kServoStatus)),
        driveTopic_(p, transport::topicName(ddstest::ns(), transport::topic::kDriveState)),
        designationTopic_(p, transport::topicName(ddstest::ns(), transport::topic::kDesignation)),
        truth_(p, truthTopic_, transport::stateQos()),
        status_(p, statusTopic_, transport::stateQos(500)),
        drive_(p, driveTopic_, transport::stateQos(500)),
        designations_(p, designationTopic_, transport::latchedQos()) {}

  void poll() {
    truth_.take([&](const transport::SimTruthMsg& m, const transport::SampleMeta&) {
      truth = transport::fromMessage(m);
      haveTruth = true;
    });
    status_.take([&](const transport::ServoStatusMsg& m, const transport::SampleMeta&) {
      status = transport::fromMessage(m);
      if (status.time > latestAnswer) {
        latestAnswer = status.time;
        ++answers;
      }
      haveStatus = true;
    });
    drive_.take([&](const transport::DriveStateMsg& m, const transport::SampleMeta&) {
      const transport::DriveReport r = transport::toDriveReport(m);
      if (haveDrive && !drive.base.stopped && r.base.stopped) {
        stoppedAt = Clock::now();
        stopReason = r.base.stopReason;
        ++stops;
      }
      if (haveDrive && drive.base.stopped && !r.base.stopped) startedAt = Clock::now();
      if (!r.base.stopped) ++movingStates;
      drive = r;
      haveDrive = true;
    });
  }
  bool until(const std::function<bool()>& pred, double timeout) {
    return ddstest::eventually(
        [&] {
          poll();
          return pred();
        },
        timeout);
  }
  /// Polls for \p seconds of wall-clock time, calling \p each after every poll.
  void watchFor(double seconds, const std::function<void()>& each = {}) {
    const auto start = Clock::now();
    while (ddstest::since(start) < seconds) {
      poll();
      if (each) each();
      ddstest::sleepFor(0.005);
    }
  }
  void send(const robot::Designation& d) {
    transport::Owned<transport::DesignationMsg> m;
    transport::toMessage(d, m);
    designations_.write(*m);
  }
  /// Approach the scenario's target where the truth shows it now (the operator's click).
  void designate(std::uint32_t id) {
    poll();
    send(transport::approachTarget(truth, id));
  }
  [[nodiscard]] int designationReaders() const { return designations_.matched().current; }

  transport::SimTruth truth;
  robot::ServoStatus status;
  transport::DriveReport drive;
  bool haveTruth = false, haveStatus = false, haveDrive = false;
  double latestAnswer = -1e300;   ///< Newest frame stamp the servo answered (its status time).
  long answers = 0;               ///< Statuses with a new frame stamp: frames the servo used.
  Clock::time_point stoppedAt{};  ///< Last moving -> stopped state of vsr-drive.
  Clock::time_point startedAt{};  ///< Last stopped -> moving state.
  std::string stopReason;
  long stops = 0;
  long movingStates = 0;

 private:
  transport::Topic<transport::SimTruthMsg> truthTopic_;
  transport::Topic<transport::ServoStatusMsg> statusTopic_;
  transport::Topic<transport::DriveStateMsg> driveTopic_;
  transport::Topic<transport::DesignationMsg> designationTopic_;
  transport::Reader<transport::SimTruthMsg> truth_;
  transport::Reader<transport::ServoStatusMsg> status_;
  transport::Reader<transport::DriveStateMsg> drive_;
  transport::Writer<transport::DesignationMsg> designations_;
};

/// The five processes on ledge_8m (the paper's scenario) in lockstep, and the test's Watch.
/// Start them with ASSERT_NO_FATAL_FAILURE(set.start()).
class RoverSet {
 public:
  RoverSet() : participant(ddstest::domainOptions()), watch(participant, worldNs()) {}

  static std::string worldNs() { return ddstest::ns() + "/sim"; }

  /// Starts everything and waits (bounded) for the servo's first status.
  void start() {
    const sim::Scenario scenario = sim::loadScenario(scenarioFile("ledge_8m.yaml"));
    calib_ = ddstest::logDir() / "rover_set_calibration.yaml";
    if (!std::filesystem::exists(calib_)) calibrationFor(scenario).save(calib_);
    const std::filesystem::path devices = ddstest::logDir() / "rover_set_devices.yaml";
    {
      std::ofstream f(devices);
      f << "drive: {state_period: 0.005}\npantilt: {state_period: 0.005}\n";
    }
    world = std::make_unique<ddstest::Process>(
        "vsr-world", VSR_WORLD_EXE,
        std::vector<std::string>{scenarioFile("ledge_8m.yaml"), "--namespace", worldNs(),
                                 "--public-namespace", ddstest::ns(), "--lockstep"},
        false);
    ASSERT_TRUE(watch.until([&] { return watch.haveTruth; }, 60.0)) << "vsr-world did not start";
    deviceArgs_ = {"--backend", "world",    "--world-namespace",
                   worldNs(),   "--config", devices.string()};
    drive = std::make_unique<ddstest::Process>("vsr-drive", VSR_DRIVE_EXE, deviceArgs_);
    startHead();
    camera = std::make_unique<ddstest::Process>(
        "vsr-camera", VSR_CAMERA_EXE,
        std::vector<std::string>{"--backend", "world", "--world-namespace", worldNs()});
    startServo();
    ASSERT_TRUE(
        watch.until([&] { return watch.haveStatus && watch.designationReaders() > 0; }, 90.0))
        << "vsr-servo did not come up";
    // A few frames answered, so that a designation stamped now is not older than the servo's
    // first frame (it would be refused: restart policy).
    const long answers = watch.answers;
    ASSERT_TRUE(watch.until([&] { return watch.answers >= answers + 3; }, 60.0))
        << "vsr-servo answers no frames";
  }
  void startHead() {
    head = std::make_unique<ddstest::Process>("vsr-pantilt", VSR_PANTILT_EXE, deviceArgs_);
  }
  void startServo() {
    servo = std::make_unique<ddstest::Process>(
        "vsr-servo", VSR_SERVO_EXE,
        std::vector<std::string>{"--calib", calib_.string(), "--use-sim-time"});
  }
  /// Designates the target and waits (bounded) until the rover approaches it under way.
  void designateAndGetGoing(std::uint32_t id, double odometer = 0.3) {
    watch.designate(id);
    ASSERT_TRUE(watch.until(
        [&] {
          return watch.status.designationId == id && watch.status.state == "approaching" &&
                 watch.truth.v > 0.04 && watch.truth.odometer > odometer;
        },
        180.0))
        << "state " << watch.status.state << ": " << watch.status.message;
  }

  transport::Participant participant;
  Watch watch;
  // In start order; destroyed in reverse (the servo first).
  std::unique_ptr<ddstest::Process> world, drive, head, camera, servo;

 private:
  std::filesystem::path calib_;
  std::vector<std::string> deviceArgs_;
};

}  // namespace vsr::servotest
