// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The simulated world served over DDS (`vsr-world`): one vsr::sim::Simulator, so the drive, the
/// head and the cameras see one consistent world, served in its namespace (WorldOptions::ns,
/// default "sim") exactly as the hardware's own controllers would: a transport::DriveServer
/// (`cmd_vel`, the scenario's speed limits, its own watchdog), a transport::PanTiltServer
/// (`head/...`) and a transport::CameraServer (`camera/...`) over the simulated devices of
/// sim_devices.h. The device processes vsr-drive, vsr-pantilt and vsr-camera with `--backend
/// world` talk to these, and the controller talks to the device processes.
///
/// The world also publishes, in the controller's namespace (WorldOptions::publicNs): simulated
/// time on `clock` (rosgraph_msgs/Clock, for use_sim_time clients) and the chassis attitude on
/// `imu` (sensor_msgs/Imu); and in its own namespace its ground truth on `truth`
/// (vsrover_msgs/SimTruth).
///
/// Time, free-running (the default): simulated time advances with the wall clock times
/// WorldOptions::timeScale, in steps of 1 / WorldOptions::rate (a step that falls behind is not
/// caught up: the world then runs slower than asked and says so). Frames are rendered every
/// 1 / WorldOptions::cameraRate simulated seconds; the truth goes out every 0.1 simulated s.
///
/// Time, lockstep (WorldOptions::lockstep): the world's clock drives every process (lockstep.h).
/// Per frame the world waits for the controller's answer and for its drive command to arrive,
/// then advances one frame period (1 / cameraRate) in one Simulator step, as the closed loop in
/// one process does (closed_loop.h); without an answer within LockstepOptions::timeout (wall
/// clock) it advances anyway. While it waits it repeats the clock and the truth every 50 ms
/// (wall clock) for late joiners: a restarted servo needs a clock sample.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "vsrover/sim/scenario.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/simrover/lockstep.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/participant.h"

namespace vsr::simrover {

/// How the world serves and steps (vsr-world's command line sets these).
struct WorldOptions {
  /// Namespace of the devices the world serves and of its ground truth. Default "sim".
  std::string ns = "sim";
  /// Namespace of the clock and the imu, where the controller reads them; with lockstep also
  /// where the controller's answers and the device processes' states are read. Default none.
  std::string publicNs;
  /// Stereo frames per simulated second (0 .. 100]; with lockstep, 1 / cameraRate is the step.
  /// Default 10, the controller's period.
  double cameraRate = 10.0;
  /// Render and serve the cameras (false: drive and head only, not with lockstep). Default true.
  bool cameras = true;
  /// Free-running: simulation steps per wall-clock second (1 .. 1000). Default 50.
  double rate = 50.0;
  /// Free-running: simulated seconds per wall-clock second (0 .. 100]. Default 1.
  double timeScale = 1.0;
  /// Lockstep time instead of free-running (see the file comment). Default false.
  bool lockstep = false;
  /// The bounds of the lockstep waits.
  LockstepOptions lockstepOptions;
  /// Period of the world's drive and head states (s); std::nullopt: the servers' default
  /// (0.05 s), with lockstep 0.005 s (lockstep waits for states that show the frame's time).
  std::optional<double> statePeriod;
  /// \throws vsr::InvalidArgument naming the field and its range, a bad namespace, or lockstep
  /// without the cameras.
  void validate() const;
};

/// The world: simulator, device servers and publishers. Single-threaded: run() does everything.
class World {
 public:
  /// Builds the world of \p scenario and its servers on \p participant (which must outlive it);
  /// \p events receives what the servers and the world report (start, progress, falling behind,
  /// stop; transport::logEvents() logs them). \throws vsr::InvalidArgument (options),
  /// transport::DdsError.
  World(const transport::Participant& participant, const sim::Scenario& scenario,
        const WorldOptions& options, transport::EventHandler events = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Serves and steps the world until \p stop returns true (asked at least every 50 ms of wall
  /// clock), then stops the base ("shutdown") and reports where the world stopped.
  void run(const std::function<bool()>& stop);

  [[nodiscard]] const WorldOptions& options() const;
  /// The simulator (its time and truth).
  [[nodiscard]] const sim::Simulator& simulator() const;
  /// Stereo frames rendered so far (the ground truth's `frame` field).
  [[nodiscard]] std::uint64_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsr::simrover
