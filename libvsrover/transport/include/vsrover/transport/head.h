// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The pan-tilt head over DDS: PanTiltServer (device side, run by vsr-pantilt and vsr-world)
/// wraps any robot::PanTilt, and DdsPanTilt (controller side) implements robot::PanTilt.
///
/// Topics:
///  - `head/command`, sensor_msgs/JointState: `name` lists "pan" and/or "tilt"; either
///    `position` (angles, rad: move there at the head's rate limit and hold) or `velocity`
///    (rates, rad/s: move until the next command; all zero: stop and hold) has one value per
///    name; `effort` is empty.
///    Angles outside the joint limits, rates above max_rate, non-finite values, unknown or
///    repeated names, both or neither of position and velocity: rejected, never applied.
///  - `head/joint_states`, sensor_msgs/JointState: name [pan, tilt], position, velocity.
///  - `head/status`, vsrover_msgs/HeadStatus (latched): mode, targets, limits, counters.
///
/// Fail-safe: rate commands expire: when none arrived for `rateTimeout`, or the writer of the
/// one in force disappears, the head stops and holds its position (MODE_HOLD). In rate mode an
/// axis that reaches a joint limit is stopped there. Position commands need no refresh. Late,
/// duplicate and pre-stop samples are dropped as by the drive (drive.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vsrover/config/yaml.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/waitset.h"

namespace vsr::transport {

namespace detail {
class CommandGate;
}

/// What the head is doing (HeadStatus.mode).
enum class HeadMode : std::uint8_t { kHold = 0, kPosition = 1, kRate = 2 };

/// Everything HeadStatus carries.
struct HeadStatusReport {
  double time = 0.0;
  HeadMode mode = HeadMode::kHold;
  double targetPan = 0.0;
  double targetTilt = 0.0;
  double panRate = 0.0;  ///< Rate command in force.
  double tiltRate = 0.0;
  robot::HeadLimits limits;
  double rateTimeout = 0.0;
  std::uint32_t accepted = 0;
  std::uint32_t rejected = 0;
  std::uint32_t dropped = 0;
  std::string lastRejection;
};

/// PanTiltServer options. YAML (vsr-pantilt --config, section `pantilt`): snake_case names.
struct PanTiltServerOptions {
  /// Rate commands older than this stop the head (s, 0.02 .. 10). Default 0.3.
  double rateTimeout = 0.3;
  /// Samples older than this at arrival are dropped as late (s, 0 .. 10; 0: no check). Default 0.3.
  double maxCommandAge = 0.3;
  double statePeriod = 0.05;  ///< JointState period (s, 0.005 .. 1). Default 0.05.
  double statusPeriod =
      0.5;  ///< HeadStatus period (s, 0.01 .. 10; also sent on change). Default 0.5.
  /// Rate commands are re-sent to the backend at least this often (s, 0.005 .. 1). Default 0.05.
  double backendPeriod = 0.05;
  /// Narrower limits than the backend's (rad, rad/s); unset keeps the backend's.
  std::optional<double> panMin, panMax, tiltMin, tiltMax, maxRate;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
  /// The backend's limits narrowed by the set fields. \throws vsr::InvalidArgument when the
  /// result is empty (min > max) or a narrowed limit lies outside the backend's.
  [[nodiscard]] robot::HeadLimits effectiveLimits(const robot::HeadLimits& backend) const;
};

/// Reads the fields present in \p node (unknown keys are vsr::ConfigError) and validates.
void readPanTiltOptions(const config::Node& node, PanTiltServerOptions& options);
/// Run-time parameter set: rate_timeout may not change (the others may).
void readPanTiltRuntimeParameters(const config::Node& node, PanTiltServerOptions& options);
[[nodiscard]] std::string toYaml(const PanTiltServerOptions& options);

/// A validated head command.
struct HeadCommand {
  HeadMode mode = HeadMode::kPosition;  ///< kPosition or kRate.
  std::optional<double> pan;            ///< Angle or rate of each named axis.
  std::optional<double> tilt;
};

/// Parses and validates a JointState head command against \p limits. Returns the command, or
/// std::nullopt with \p why set to the reason.
[[nodiscard]] std::optional<HeadCommand> parseHeadCommand(const JointStateMsg& msg,
                                                          const robot::HeadLimits& limits,
                                                          std::string& why);

/// The device side. Single-threaded like DriveServer.
class PanTiltServer {
 public:
  /// \throws vsr::InvalidArgument (options, namespace, limits), DdsError.
  PanTiltServer(const Participant& participant, robot::PanTilt& backend,
                const PanTiltServerOptions& options, std::string_view ns = "",
                EventHandler events = {});
  ~PanTiltServer();
  void attach(WaitSet& waitset) const;
  /// Handles commands and statuses, runs the rate timeout and limits, publishes when due.
  /// Returns the seconds until it needs to run again.
  double process();
  /// Stops a rate motion and holds (e.g. at shutdown).
  void hold(const std::string& reason);
  [[nodiscard]] const PanTiltServerOptions& options() const { return options_; }
  /// Run-time change (rateTimeout must be unchanged). \throws vsr::InvalidArgument.
  void setOptions(const PanTiltServerOptions& options);
  [[nodiscard]] HeadStatusReport report() const;

 private:
  using Clock = std::chrono::steady_clock;
  void handleStatuses();
  void handleCommand(const JointStateMsg& msg, const SampleMeta& meta);
  void enforceRateLimits(const robot::HeadState& s);
  void publishState(const robot::HeadState& s);
  void publishStatus();

  robot::PanTilt& backend_;
  PanTiltServerOptions options_;
  robot::HeadLimits limits_;
  Topic<JointStateMsg> cmdTopic_;
  Topic<JointStateMsg> stateTopic_;
  Topic<HeadStatusMsg> statusTopic_;
  Reader<JointStateMsg> reader_;
  Writer<JointStateMsg> stateWriter_;
  Writer<HeadStatusMsg> statusWriter_;
  std::unique_ptr<detail::CommandGate> gate_;  // writers, sample screening, counters

  HeadMode mode_ = HeadMode::kHold;
  double targetPan_ = 0.0;
  double targetTilt_ = 0.0;
  double panRate_ = 0.0;  // requested rates
  double tiltRate_ = 0.0;
  double sentPanRate_ = 0.0;  // after joint-limit stops
  double sentTiltRate_ = 0.0;
  Clock::time_point lastRate_;
  Clock::time_point lastBackend_;
  Clock::time_point lastState_;
  Clock::time_point lastStatus_;
  bool statusDirty_ = true;
  dds_time_t holdTime_ = 0;
};

/// Options of the controller-side head client.
struct DdsPanTiltOptions {
  std::string ns;  ///< Namespace of the head's topics. Default empty.
  double commandDeadline =
      0.3;  ///< Deadline the command writer offers (s, 0.01 .. 10). Default 0.3.
  void validate() const;
};

/// robot::PanTilt over DDS. Thread-safe. A position command is re-sent when a head server
/// (re)appears, since samples written before matching are lost.
class DdsPanTilt : public robot::PanTilt {
 public:
  explicit DdsPanTilt(const Participant& participant, const DdsPanTiltOptions& options = {});
  /// The limits from head/status. \throws DdsError when no status arrived yet (waitForServer).
  [[nodiscard]] robot::HeadLimits limits() const override;
  void commandAngles(double pan, double tilt) override;
  void commandRates(double panRate, double tiltRate) override;
  /// The latest joint state (default-constructed before the first).
  [[nodiscard]] robot::HeadState state() const override;
  [[nodiscard]] std::optional<HeadStatusReport> status() const;
  /// Waits until a head server matched the commands and its status and state arrived.
  bool waitForServer(double timeoutSeconds) const;
  [[nodiscard]] bool connected() const;

 private:
  void poll() const;
  void send(HeadMode mode, double pan, double tilt) const;
  Topic<JointStateMsg> cmdTopic_;
  Topic<JointStateMsg> stateTopic_;
  Topic<HeadStatusMsg> statusTopic_;
  Writer<JointStateMsg> writer_;
  Reader<JointStateMsg> stateReader_;
  Reader<HeadStatusMsg> statusReader_;
  mutable std::mutex mutex_;
  mutable std::optional<robot::HeadState> state_;
  mutable std::optional<HeadStatusReport> status_;
  mutable std::optional<std::pair<double, double>> lastAngles_;
  mutable int matched_ = 0;
};

/// HeadStatus message -> report.
[[nodiscard]] HeadStatusReport toHeadStatusReport(const HeadStatusMsg& msg);
/// JointState with names pan/tilt -> HeadState; std::nullopt when a joint is missing.
[[nodiscard]] std::optional<robot::HeadState> toHeadState(const JointStateMsg& msg);

}  // namespace vsr::transport
