// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-servo: the vision-based controller as a DDS process.
//
//   vsr-servo --calib CALIBRATION.yaml [--preset default|paper] [--config FILE] [--use-sim-time]
//             [--no-attitude] [--max-designation-age S] [--max-frame-age S] [--wait-for-devices S]
//             [--domain N] [--namespace NS] [--log-level L]
//
// Runs vsr::control::VisualServo, unchanged from `vsr-sim run`, over the DDS clients of the
// rover's devices (DdsDevices: rt/<ns>/cmd_vel, head/..., camera/..., clock with
// --use-sim-time, imu). One control cycle per stereo frame. It takes the operator's
// designations on rt/<ns>/vsrover/designation (latched) and run-time parameters as the `servo`
// node (rt/<ns>/vsrover/servo/parameters, answered on .../parameter_status), and publishes
// vsrover_msgs/ServoStatus on rt/<ns>/vsrover/servo/status after every cycle, stamped with the
// capture time of the frame the cycle processed (vsr-world --lockstep waits for it). The rules
// for designations, parameters and restarts are in servo_node.h and docs/topics.md: a
// restarted vsr-servo is idle, refuses the latched designation from before its start, and
// commands nothing until a fresh designation arrives. Frames older than --max-frame-age on the
// controller's clock are dropped before the controller sees them (fresh_frame_camera.h): stale
// images never steer the rover; the controller treats them as dropped frames and stops the base
// after max_dropped_frames of them (grab_timeout 0.25 s here, below the drive's deadline).
// On-board command sequences (control/sequence.h) come in and their panorama frames and report
// go out through transport::SequenceChannel.
#include <chrono>
#include <cmath>
#include <optional>

#include <spdlog/spdlog.h>

#include "vsrover/control/control_yaml.h"
#include "vsrover/control/fresh_frame_camera.h"
#include "vsrover/control/sequence.h"
#include "vsrover/control/servo_node.h"
#include "vsrover/stereo/calibration.h"
#include "vsrover/transport/devices.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/sequence_channel.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

namespace {

namespace ctl = vsr::control;
namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

// vsr-servo's grab timeout (s): below vsr-drive's 0.3 s command deadline.
constexpr double kGrabTimeout = 0.25;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The vision-based controller as a DDS process: VisualServo over the rover's DDS "
      "devices; designations in, servo status out, run-time parameters as node 'servo'."};
  vsr::transport::ProgramOptions common;
  vsr::app::addProgramOptions(app, common);
  std::string calibFile;
  std::string preset = "default";
  std::string config;
  bool useSimTime = false;
  bool noAttitude = false;
  double waitDevices = 60.0;
  ctl::ServoNodeOptions nodeOptions;
  ctl::FreshFrameOptions freshOptions;
  app.add_option("--calib", calibFile, "stereo calibration file (vsr-calibrate, vsr-launch)")
      ->required();
  app.add_option("--preset", preset, "controller preset: default or paper")
      ->check(CLI::IsMember({"default", "paper"}));
  app.add_option("--config", config, "controller options YAML (docs/control.md), over the preset");
  app.add_flag("--use-sim-time", useSimTime,
               "take time from rt/<ns>/clock (vsr-world), like ROS 2 use_sim_time");
  app.add_flag("--no-attitude", noAttitude, "do not read the chassis attitude from rt/<ns>/imu");
  app.add_option(
      "--max-designation-age", nodeOptions.maxDesignationAge,
      "refuse designations stamped further than this from the latest frame (s; default 5)");
  app.add_option(
      "--max-frame-age", freshOptions.maxAge,
      "drop frames captured longer ago than this on the controller's clock (s; default 0.3)");
  app.add_option("--wait-for-devices", waitDevices,
                 "give up when the drive, head and camera are not all there after this many "
                 "seconds (default 60)");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-servo", [&]() -> int {
    tr::DomainOptions domain;
    if (!vsr::transport::startProgram("vsr-servo", common, domain)) return 0;
    if (!(waitDevices > 0.0 && waitDevices <= 3600.0)) {
      throw vsr::InvalidArgument("--wait-for-devices " + std::to_string(waitDevices) +
                                 " must be in (0, 3600] s");
    }
    nodeOptions.validate();
    freshOptions.validate();
    ctl::ServoOptions options = ctl::ServoOptions::preset(preset);
    // Over DDS a cycle without a frame re-sends the last command (VisualServo) to keep the
    // drive's watchdog fed; that needs the grab to give up before the drive's command deadline
    // (0.3 s), else the base would stop, be re-commanded blind and stop again. --config can set
    // another grab_timeout.
    options.grabTimeout = kGrabTimeout;
    if (!config.empty()) {
      const vsr::config::Node root = vsr::config::loadFile(config);
      vsr::config::read(root.isMap() && root.has("control") ? root.child("control") : root,
                        options);
    }
    const vsr::StereoCalibration calibration = vsr::StereoCalibration::load(calibFile);

    tr::Participant participant(domain);
    tr::DdsDevicesOptions deviceOptions;
    deviceOptions.ns = common.ns;
    deviceOptions.useSimTime = useSimTime;
    deviceOptions.attitude = !noAttitude;
    tr::DdsDevices rover(participant, deviceOptions);
    const auto waitStart = Clock::now();
    for (;;) {
      const std::string missing = rover.waitForServers(1.0);
      if (missing.empty()) break;
      if (tr::stopRequested()) return 0;
      if (since(waitStart) >= waitDevices) {
        throw vsr::IoError("no " + missing + " after " + std::to_string(waitDevices) +
                           " s (namespace '" + common.ns +
                           "'): are vsr-drive, vsr-pantilt, "
                           "vsr-camera (and vsr-world with --use-sim-time) running?");
      }
      spdlog::info("waiting for {}", missing);
    }
    vsr::robot::Devices devices = rover.devices();
    ctl::FreshFrameCamera fresh(*devices.camera, *devices.clock, freshOptions);
    devices.camera = &fresh;
    ctl::ServoNode node(devices, calibration, options, nodeOptions);
    const vsr::robot::CameraModel cam = node.servo().camera();
    spdlog::info(
        "servo ready: preset {}{}, camera {}x{}, period {} s, {} time, attitude {}, "
        "max frame age {} s",
        preset, config.empty() ? "" : " + " + config, cam.width, cam.height, options.period,
        useSimTime ? "simulated" : "system", noAttitude ? "off" : "on", freshOptions.maxAge);

    tr::Topic<tr::DesignationMsg> designationTopic(
        participant, tr::topicName(common.ns, tr::topic::kDesignation));
    tr::Reader<tr::DesignationMsg> designations(participant, designationTopic, tr::latchedQos());
    tr::Topic<tr::ServoStatusMsg> statusTopic(participant,
                                              tr::topicName(common.ns, tr::topic::kServoStatus));
    tr::Writer<tr::ServoStatusMsg> statusWriter(participant, statusTopic, tr::stateQos());
    std::uint32_t revision = 0;
    tr::ParameterServer params(
        participant, common.ns, "servo",
        [&](const vsr::config::Node& root) { return node.setParameters(root); },
        node.parametersYaml(), vsr::transport::logEvents());

    auto publish = [&] {
      vsr::robot::ServoStatus s = node.status();
      s.parametersRevision = revision;
      tr::Owned<tr::ServoStatusMsg> m;
      tr::toMessage(s, m);
      if (!statusWriter.tryWrite(*m)) spdlog::warn("could not write the servo status");
    };
    std::string lastMessage;
    auto logMessage = [&] {
      if (node.message() != lastMessage) {
        lastMessage = node.message();
        spdlog::info("{}", lastMessage);
      }
    };

    // The sequence's approach step is handed to the node like any designation; its head moves
    // go to the rover's head directly (the node is released meanwhile).
    ctl::SequenceExecutor executor(node, rover.devices());
    std::optional<vsr::robot::Designation> fromSequence;
    auto running = [&] { return "running: " + executor.describe() + "\n"; };
    tr::SequenceChannel sequences(
        participant, common.ns,
        [&](const vsr::config::Node& root) {
          const ctl::Sequence s = ctl::parseSequence(root);
          if (std::optional<vsr::robot::Designation> d = executor.start(s)) fromSequence = d;
          spdlog::info("sequence {} accepted: {}", s.id,
                       s.release ? "release" : executor.describe());
          return running();
        },
        running());
    std::optional<vsr::robot::Designation> pending;
    long cycles = 0;
    long framesLost = 0;
    auto lastReport = Clock::now();
    long reportedCycles = 0;
    std::uint64_t staleLogged = 0;
    auto lastStaleLog = Clock::now() - std::chrono::seconds(10);
    while (!tr::stopRequested()) {
      if (params.process() > 0 && params.last().accepted) revision = params.last().revision;
      designations.take([&](const tr::DesignationMsg& m, const tr::SampleMeta&) {
        const vsr::robot::Designation d = tr::fromMessage(m);
        if (!pending || d.id > pending->id) pending = d;
      });
      sequences.process();
      if (fromSequence && (!pending || fromSequence->id > pending->id)) pending = fromSequence;
      fromSequence.reset();
      if (pending && node.haveFrame()) {
        const ctl::DesignationOutcome o = node.handle(*pending);
        pending.reset();
        if (o.accepted) {
          spdlog::info("{}", o.message);
        } else {
          spdlog::warn("{}", o.message);
        }
        lastMessage = node.message();
        publish();
      }
      const ctl::CycleRecord& r = node.cycle();
      ++cycles;
      if (!r.frame) ++framesLost;
      executor.afterCycle(r);
      for (const ctl::PanoramaFrame& f : executor.takeFrames()) {
        sequences.publishFrame(f.image, f.time, f.label);
        spdlog::info("{}", f.label);
      }
      if (std::optional<std::string> report = executor.takeReport()) {
        sequences.publishReport(*report, r.frameTime);
        spdlog::info("sequence report:\n{}", *report);
      }
      publish();
      logMessage();
      if (fresh.stale() > staleLogged && since(lastStaleLog) >= 1.0) {
        spdlog::warn(
            "{} stale frame(s) dropped, not used (latest {:.3f} s old; max frame age {} s); "
            "{} in all",
            fresh.stale() - staleLogged, fresh.lastStaleAge(), freshOptions.maxAge, fresh.stale());
        staleLogged = fresh.stale();
        lastStaleLog = Clock::now();
      }
      if (since(lastReport) >= 10.0) {
        const vsr::robot::ServoStatus s = node.status();
        spdlog::info(
            "t = {:.1f} s: {} cycles ({:.1f}/s wall), state {}, range {:.2f} m, v {:.3f} m/s, "
            "{} without a frame, {} stale frames dropped",
            s.time, cycles, static_cast<double>(cycles - reportedCycles) / since(lastReport),
            s.state, s.range, s.vCommand, framesLost, fresh.stale());
        reportedCycles = cycles;
        lastReport = Clock::now();
      }
    }
    node.stop("vsr-servo stopped (signal " + std::to_string(tr::stopSignal()) + ")");
    publish();
    logMessage();
    spdlog::info("stopped after {} cycles ({} without a frame, {} stale frames dropped)", cycles,
                 framesLost, fresh.stale());
    return 0;
  });
}
