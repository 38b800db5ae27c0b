// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-world: the simulated world, in its own process.
//
//   vsr-world SCENARIO.yaml [--namespace sim] [--rate 50] [--camera-rate 10] [--time-scale 1]
//             [--no-cameras] [--domain N]
//
// Owns the one vsr::sim::Simulator, so the drive, the head and the cameras see one consistent
// world, and serves them over DDS in its namespace (default "sim") exactly as the hardware's
// own controllers would: a DriveServer (rt/sim/cmd_vel, limits of the scenario's base, its own
// watchdog), a PanTiltServer (rt/sim/head/...), a CameraServer (rt/sim/camera/...). The device
// processes vsr-drive, vsr-pantilt and vsr-camera with `--backend world` talk to these, and
// the controller talks to the device processes. The world also publishes, in the controller's
// namespace (--public-namespace, default none): simulated time on rt/clock
// (rosgraph_msgs/Clock, for use_sim_time clients) and the chassis attitude on rt/imu
// (sensor_msgs/Imu); and its ground truth on rt/sim/truth (vsrover_msgs/SimTruth).
//
// Time, free-running (default): simulated time advances with the wall clock times --time-scale,
// in steps of 1/--rate (a step that falls behind is not caught up: the world then runs slower
// than asked and says so). Frames are rendered every 1/--camera-rate simulated seconds.
//
// Time, --lockstep: the world's clock drives every process (vsrover/simrover/lockstep.h). Per
// frame the world waits for the controller's answer (vsr-servo's ServoStatus stamped with the
// frame's time) and for its drive command to arrive, then advances one frame period
// (1/--camera-rate) in one Simulator::step, as `vsr-sim run` does; without an answer within
// --lockstep-timeout (wall clock) it advances anyway. The loop then runs as fast as the
// processes allow.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <spdlog/spdlog.h>

#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/lockstep.h"
#include "vsrover/simrover/sim_devices.h"
#include "vsrover/transport/camera.h"
#include "vsrover/transport/devices.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

namespace {

namespace tr = vsr::transport;

tr::SimTruth toTruth(const vsr::sim::Truth& t, std::uint64_t frame) {
  tr::SimTruth s;
  s.time = t.time;
  s.x = t.chassis.x;
  s.y = t.chassis.y;
  s.z = t.chassis.z;
  s.yaw = t.chassis.yaw;
  s.pitch = t.chassis.pitch;
  s.roll = t.chassis.roll;
  s.pan = t.pan;
  s.tilt = t.tilt;
  s.v = t.drive.v;
  s.w = t.drive.w;
  s.odometer = t.odometer;
  s.range = t.range;
  s.groundDistance = t.groundDistance;
  s.targetInImage = t.left.inFront && t.left.inImage;
  s.targetU = t.left.pixel.x;
  s.targetV = t.left.pixel.y;
  s.frame = frame;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The simulated world in its own process: serves the simulated rover's drive, head "
               "and cameras over DDS (namespace sim) for vsr-drive/vsr-pantilt/vsr-camera "
               "--backend world, and publishes clock, imu and ground truth."};
  vsr::transport::ProgramOptions common;
  common.ns = "sim";
  vsr::app::addProgramOptions(app, common);
  std::string scenarioFile;
  std::string publicNs;
  double rate = 50.0;
  double cameraRate = 10.0;
  double timeScale = 1.0;
  bool noCameras = false;
  app.add_option("scenario", scenarioFile, "scenario YAML (data/scenarios/...)")->required();
  app.add_option("--public-namespace", publicNs, "namespace of clock and imu (default: none)");
  app.add_option("--rate", rate, "simulation steps per wall-clock second (default 50)");
  app.add_option("--camera-rate", cameraRate, "stereo frames per simulated second (default 10)");
  app.add_option("--time-scale", timeScale, "simulated seconds per wall-clock second (default 1)");
  app.add_flag("--no-cameras", noCameras, "do not render (drive and head only)");
  bool lockstep = false;
  vsr::simrover::LockstepOptions lockstepOptions;
  std::optional<double> statePeriod;
  app.add_flag("--lockstep", lockstep,
               "advance one frame period per answer of the controller (vsr-servo), as fast as "
               "the processes allow (--rate and --time-scale do not apply)");
  app.add_option("--lockstep-timeout", lockstepOptions.timeout,
                 "with --lockstep: advance without an answer after this many wall-clock seconds "
                 "(default 0.2)");
  app.add_option("--state-period", statePeriod,
                 "period of the world's drive and head states (s; default 0.05, with --lockstep "
                 "0.005)");
  CLI11_PARSE(app, argc, argv);

  return vsr::app::runMain("vsr-world", [&]() -> int {
    tr::DomainOptions domain;
    if (!vsr::transport::startProgram("vsr-world", common, domain)) return 0;
    if (!(rate >= 1.0 && rate <= 1000.0)) throw vsr::InvalidArgument("--rate must be in 1 .. 1000");
    if (!(cameraRate > 0.0 && cameraRate <= 100.0)) throw vsr::InvalidArgument("--camera-rate must be in (0, 100]");
    if (!(timeScale > 0.0 && timeScale <= 100.0)) throw vsr::InvalidArgument("--time-scale must be in (0, 100]");
    tr::validateNamespace(publicNs);
    const vsr::sim::Scenario scenario = vsr::sim::loadScenario(scenarioFile);
    vsr::sim::Simulator sim(scenario);
    spdlog::info("scenario '{}': {}", scenario.name, scenario.description);

    tr::Participant participant(domain);
    vsr::simrover::SimDriveBase base(sim);
    vsr::simrover::SimPanTilt head(sim);
    if (lockstep && noCameras) throw vsr::InvalidArgument("--lockstep needs the cameras (no --no-cameras)");
    lockstepOptions.validate();
    tr::DriveServerOptions driveOptions;
    driveOptions.maxSpeed = scenario.sim.drive.maxSpeed;
    driveOptions.maxTurnRate = scenario.sim.drive.maxTurnRate;
    tr::PanTiltServerOptions headOptions;
    if (statePeriod || lockstep) {
      driveOptions.statePeriod = headOptions.statePeriod = statePeriod.value_or(0.005);
    }
    tr::DriveServer drive(participant, base, driveOptions, common.ns, vsr::transport::logEvents());
    tr::PanTiltServer pantilt(participant, head, headOptions, common.ns, vsr::transport::logEvents());
    std::optional<tr::CameraServer> camera;
    if (!noCameras) {
      camera.emplace(participant, vsr::simrover::cameraModel(sim), tr::CameraServerOptions{},
                     common.ns);
    }

    tr::Topic<tr::ClockMsg> clockTopic(participant, tr::topicName(publicNs, tr::topic::kClock));
    tr::Writer<tr::ClockMsg> clock(participant, clockTopic, tr::sensorQos());
    tr::Topic<tr::ImuMsg> imuTopic(participant, tr::topicName(publicNs, tr::topic::kImu));
    tr::Writer<tr::ImuMsg> imu(participant, imuTopic, tr::sensorQos());
    tr::Topic<tr::SimTruthMsg> truthTopic(participant, tr::topicName(common.ns, tr::topic::kTruth));
    tr::Writer<tr::SimTruthMsg> truth(participant, truthTopic, tr::stateQos());

    tr::WaitSet waitset(participant);
    drive.attach(waitset);
    pantilt.attach(waitset);

    std::uint64_t frames = 0;
    vsr::sim::StereoFrame rendered;
    vsr::robot::StereoFrame out;
    auto publishClock = [&] {
      tr::ClockMsg c{};
      c.clock = tr::toTimeMsg(sim.time());
      (void)clock.tryWrite(c);
    };
    auto publishTruth = [&] {
      const vsr::sim::Truth tt = sim.truth();
      vsr::transport::Owned<tr::SimTruthMsg> m;
      tr::toMessage(toTruth(tt, frames), m);
      (void)truth.tryWrite(*m);
      tr::ImuMsg i{};
      i.header.stamp = tr::toTimeMsg(tt.time);
      i.header.frame_id = const_cast<char*>("base_link");
      tr::quaternionFromRollPitchYaw(tt.chassis.roll, tt.chassis.pitch, tt.chassis.yaw,
                                     i.orientation.x, i.orientation.y, i.orientation.z,
                                     i.orientation.w);
      // Body rates (x forward, y left, z up): roll about x, pitch nose-up is about -y.
      i.angular_velocity.x = tt.rollRate;
      i.angular_velocity.y = -tt.pitchRate;
      i.angular_velocity.z = tt.yawRate;
      i.linear_acceleration_covariance[0] = -1.0;  // not measured (ROS convention)
      (void)imu.tryWrite(i);
    };
    auto render = [&] {
      sim.renderStereo(rendered);
      out.time = sim.time();
      out.sequence = ++frames;
      std::swap(out.left, rendered.left);
      std::swap(out.right, rendered.right);
    };
    auto publishFrame = [&] {
      camera->publish(out);
      std::swap(out.left, rendered.left);
      std::swap(out.right, rendered.right);
    };

    if (lockstep) {
      // The world's clock drives everyone (simrover::Lockstep): one frame period per answer.
      using Clock = std::chrono::steady_clock;
      vsr::simrover::Lockstep ls(participant, publicNs, lockstepOptions);
      ls.attach(waitset);
      const double period = 1.0 / cameraRate;
      auto since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
      };
      publishClock();
      publishTruth();
      render();
      ls.advanced();
      auto lastRepeat = Clock::now();
      auto lastReport = lastRepeat;
      std::uint64_t reportedFrames = 0;
      spdlog::info("world ready (lockstep): namespace '{}', {} s per frame, answers from '{}', "
                   "timeout {} s", common.ns, period,
                   tr::topicName(publicNs, tr::topic::kServoStatus), lockstepOptions.timeout);
      while (!tr::stopRequested()) {
        drive.process();
        pantilt.process();
        const vsr::simrover::LockstepStep next = ls.poll(sim.time(), drive);
        if (next.action == vsr::simrover::LockstepAction::kPublishFrame) {
          publishFrame();
          ls.framePublished();
        }
        if (next.action == vsr::simrover::LockstepAction::kAdvance) {
          sim.step(period);
          publishClock();
          publishTruth();
          render();
          ls.advanced();
          lastRepeat = Clock::now();
          continue;
        }
        // While waiting, repeat the clock and the truth for late joiners (a restarted servo
        // needs a clock sample).
        if (since(lastRepeat) >= 0.05) {
          publishClock();
          publishTruth();
          lastRepeat = Clock::now();
        }
        if (since(lastReport) >= 10.0) {
          spdlog::info(
              "t = {:.1f} s: {:.1f} frames per wall-clock second, {} answered, {} timed out",
              sim.time(), static_cast<double>(frames - reportedFrames) / since(lastReport),
              ls.answers(), ls.timeouts());
          reportedFrames = frames;
          lastReport = Clock::now();
        }
        if (next.wait > 0.0) waitset.wait(std::min(next.wait, 0.05));
      }
      spdlog::info("lockstep: {} frames answered by the controller, {} advanced without an answer",
                   ls.answers(), ls.timeouts());
    } else {
      using Clock = std::chrono::steady_clock;
      const auto tick = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
      auto last = Clock::now();
      auto nextTick = last + tick;
      double nextFrame = sim.time();
      double nextTruth = sim.time();
      double behind = 0.0;
      bool warnedBehind = false;
      spdlog::info("world ready: namespace '{}', {} Hz steps, {} frames/s, time x{}", common.ns, rate,
                   noCameras ? 0.0 : cameraRate, timeScale);
      while (!tr::stopRequested()) {
        drive.process();
        pantilt.process();
        const auto now = Clock::now();
        if (now >= nextTick) {
          const double wall = std::chrono::duration<double>(now - last).count();
          const double dt = std::min(wall, 4.0 / rate) * timeScale;  // no catching up after stalls
          behind += std::max(0.0, wall - 4.0 / rate) * timeScale;
          last = now;
          nextTick = std::max(nextTick + tick, now);
          sim.step(dt);
          publishClock();
          const double t = sim.time();
          if (camera && t >= nextFrame) {
            nextFrame += 1.0 / cameraRate;
            if (nextFrame < t) nextFrame = t + 1.0 / cameraRate;
            render();
            publishFrame();
          }
          if (t >= nextTruth) {
            nextTruth = t + 0.1;
            publishTruth();
          }
          if (behind > 1.0 && !warnedBehind) {
            spdlog::warn("the world runs behind the wall clock (rendering or load): {:.1f} simulated "
                         "seconds lost so far", behind);
            warnedBehind = true;
          }
        }
        const double untilTick = std::chrono::duration<double>(nextTick - Clock::now()).count();
        waitset.wait(std::clamp(untilTick, 0.0, 0.05));
      }
    }
    drive.stop("shutdown");
    spdlog::info("world stopped at t = {:.2f} s after {} frames", sim.time(), frames);
    return 0;
  });
}
