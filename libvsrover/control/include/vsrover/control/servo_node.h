// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The vision-based controller as a node: VisualServo on any robot::Devices, with the
/// operator's designations (robot::Designation), run-time parameters and the status it reports
/// (robot::ServoStatus). No DDS in here: vsr-servo runs it over the rover's DDS devices and
/// moves designations, statuses and parameter sets between the node and the topics; tests run
/// it on the simulated rover in their own process.
///
/// Designations (vsrover_msgs/Designation, rt/<ns>/vsrover/designation, latched):
///  - each is handled once, by id: ids must increase; one not above the last id handled is a
///    duplicate and ignored;
///  - FIXATE designates the pixel (the head centres and tracks it, the base does not move);
///    APPROACH designates it and drives to it (vsr-sim run's designate() + approach()); APPROACH
///    with a NaN pixel approaches the feature already designated; CANCEL stops the base, holds
///    the head and aborts;
///  - refused, reported and never applied: a pixel that is not finite or outside the image, a
///    stopping distance out of range, a stamp older than the first frame this node grabbed (a
///    designation made before the servo (re)started: it is not resumed, because the clicked
///    pixel refers to an image taken before the rover moved on; the operator designates
///    again), and a stamp more than maxDesignationAge away from the latest frame.
///  The supervisor's auto_approach is always off here: the designation's action decides.
///
/// Parameters (the `servo` node's parameter sets, YAML of vsrover/control/control_yaml.h onto
/// the options in force): validated completely (unknown keys, bad values, correlator settings
/// that do not match the calibration) before anything changes; applied only between
/// designations (idle, arrived or aborted), refused while a designation is served.
///
/// Restart: a new node is idle and sends no command until a fresh designation arrives; the
/// latched designation from before the crash is refused by its stamp (see above).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "vsrover/config/yaml.h"
#include "vsrover/control/servo.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/robot/operator.h"
#include "vsrover/stereo/calibration.h"

namespace vsr::control {

/// Options of the node (besides the controller's own).
struct ServoNodeOptions {
  /// A designation stamped more than this away from the latest frame is refused (s, 0 .. 3600).
  /// Default 5: an operator clicks on an image a few seconds old; the rover stands still while
  /// idle, so that image still shows what the servo sees.
  double maxDesignationAge = 5.0;
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// What became of a designation.
struct DesignationOutcome {
  bool accepted = false;   ///< Applied: the node serves it (or, for a cancel, stopped).
  bool duplicate = false;  ///< Ignored: its id was not above the last one handled.
  std::string message;     ///< What was done, or why not.
};

/// The controller node. Not thread-safe: one loop calls everything.
class ServoNode {
 public:
  /// \p devices (clock, camera, head, base; attitude optional) must outlive the node.
  /// \throws vsr::InvalidArgument, vsr::ConfigError (options, calibration), what the devices
  /// throw when asked for the camera model.
  ServoNode(const robot::Devices& devices, const StereoCalibration& calibration,
            const ServoOptions& options, const ServoNodeOptions& nodeOptions = {});
  ~ServoNode();
  ServoNode(const ServoNode&) = delete;
  ServoNode& operator=(const ServoNode&) = delete;

  /// One control cycle (waits for the next frame up to the options' grab timeout).
  const CycleRecord& cycle();
  /// Whether a frame was grabbed yet (designations wait for one).
  [[nodiscard]] bool haveFrame() const { return firstFrame_.has_value(); }
  /// Handles a designation (see the file comment). Call haveFrame() first: without a frame
  /// every designation is refused.
  DesignationOutcome handle(const robot::Designation& d);
  /// Applies a parameter set: \throws vsr::Exception (ConfigError, InvalidArgument) to refuse
  /// it, changing nothing. Returns the YAML of the options in force.
  std::string setParameters(const config::Node& root);
  /// The controller options in force (the designation's stopping distance aside), as YAML.
  [[nodiscard]] std::string parametersYaml() const;
  /// The controller options in force (auto_approach always off).
  [[nodiscard]] const ServoOptions& options() const { return options_; }
  /// Stops the base and holds the head (at shutdown); the supervisor aborts with \p why when a
  /// designation is served.
  void stop(const std::string& why);
  /// Ends the designation served or finished (aborting it with \p why when still active): the
  /// node is idle afterwards and commands neither the base nor the head until the next
  /// designation (on-board sequences take pictures with the head, sequence.h).
  void release(const std::string& why);

  /// The status after the last cycle or designation. time is the capture time of the latest
  /// frame (the ROS convention for data derived from a sensor message), so the simulated world
  /// in lockstep knows which frame was answered; the clock's time before the first frame.
  /// parametersRevision is left 0 (the program knows it).
  [[nodiscard]] robot::ServoStatus status() const;
  /// Whether a designation is being served (designated and not arrived or aborted).
  [[nodiscard]] bool active() const;
  /// The controller serving the current designation (a fresh one per designation).
  [[nodiscard]] const VisualServo& servo() const { return *servo_; }
  /// The id of the designation served or last served (0: none yet).
  [[nodiscard]] std::uint32_t designationId() const { return designationId_; }
  /// The last notable event (transition, designation outcome, refusal).
  [[nodiscard]] const std::string& message() const { return message_; }
  /// Capture time of the latest frame (NaN before the first).
  [[nodiscard]] double latestFrameTime() const;

 private:
  void rebuild(const ServoOptions& options);
  void noteTransitions();

  robot::Devices devices_;
  StereoCalibration calibration_;
  ServoNodeOptions nodeOptions_;
  ServoOptions options_;       // in force (parameters)
  ServoOptions servoOptions_;  // of servo_ (options_ + the designation's stop distance)
  std::unique_ptr<VisualServo> servo_;
  std::optional<double> firstFrame_;
  std::optional<double> latestFrame_;
  std::uint32_t lastId_ = 0;
  std::uint32_t designationId_ = 0;
  std::size_t transitionsSeen_ = 0;
  std::string message_;
  bool designated_ = false;
};

}  // namespace vsr::control
