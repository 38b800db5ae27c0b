// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The drive over DDS: DriveServer (the device side, run by vsr-drive and vsr-world) wraps any
/// robot::DriveBase (the hardware adapter, the simulator, a kinematic model) and DdsDriveBase
/// (the controller side) implements robot::DriveBase by talking to a DriveServer.
///
/// Topics: geometry_msgs/Twist on `cmd_vel` (commands: linear.x = forward speed, angular.z =
/// turn rate; the other four components must be 0) and vsrover_msgs/DriveState on
/// `drive/state`.
///
/// Fail-safe (docs/topics.md): the server stops the base (backend.stop()) when
///  - no valid command arrived for `commandTimeout` (its own watchdog, wall clock),
///  - the reader's requested deadline is missed,
///  - the writer of the command in force disappears (matched count drops, it loses liveliness,
///    or no writer is matched at all): detected from the subscription-matched and liveliness
///    statuses, since Cyclone 0.10.2 delivers no NOT_ALIVE sample after a deadline miss,
///  - a command is malformed or out of range (`stopOnRejected`).
/// After a stop it moves again only on a fresh command: a sample whose source timestamp is older
/// than the stop, older than `maxCommandAge`, or not newer than the previous sample from the
/// same writer (a duplicate) is dropped and counted, never applied. Rejected commands are never
/// applied; both are reported in DriveState (counters, last_rejection) and as events.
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

/// Everything DriveState carries.
struct DriveReport {
  robot::BaseState base;    ///< time, v, w, stopped, stopReason, odometer.
  double commandedV = 0.0;  ///< Command in force (0 while stopped).
  double commandedW = 0.0;
  double commandLatency = 0.0;  ///< Last accepted command: source timestamp to application (s).
  std::uint32_t accepted = 0;
  std::uint32_t rejected = 0;
  std::uint32_t dropped = 0;
  std::string lastRejection;
  double maxSpeed = 0.0;
  double maxTurnRate = 0.0;
  double commandTimeout = 0.0;
};

/// DriveServer options. YAML (vsr-drive --config, section `drive`): the snake_case names.
struct DriveServerOptions {
  /// |v| limit (m/s, 0 .. 10); faster commands are rejected. Default 0.09 (the paper's rover).
  double maxSpeed = 0.09;
  /// |w| limit (rad/s, 0 .. 10); faster commands are rejected. Default 0.25.
  double maxTurnRate = 0.25;
  /// Watchdog (s, 0.02 .. 10): the base stops when no valid command arrived for this long; also
  /// the deadline the command reader requests. Default 0.3 (three periods of a 10 Hz controller).
  double commandTimeout = 0.3;
  /// The command reader requests the deadline, so only writers that offer a deadline of at most
  /// commandTimeout match. false accepts any writer (e.g. a ROS 2 teleop with default QoS); the
  /// watchdog still applies. Default true.
  bool requireDeadline = true;
  /// Samples older than this at arrival (source timestamp, s, 0 .. 10; 0: no check) are dropped
  /// as late. Default 0.3.
  double maxCommandAge = 0.3;
  /// DriveState period (s, 0.005 .. 1). Default 0.05.
  double statePeriod = 0.05;
  /// The backend is re-commanded (or re-stopped) at least this often (s, 0.005 .. 1); a backend
  /// with its own watchdog (vsr-world's) needs it. Default 0.05.
  double backendPeriod = 0.05;
  /// A malformed or out-of-range command stops the base at once (otherwise it is only refused
  /// and the watchdog stops the base if no valid command follows). Default true.
  bool stopOnRejected = true;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// Reads the fields present in \p node (unknown keys are vsr::ConfigError) and validates.
void readDriveOptions(const config::Node& node, DriveServerOptions& options);
/// Same for a run-time parameter set: only max_speed, max_turn_rate, max_command_age,
/// state_period and stop_on_rejected may change while running (the others set QoS).
void readDriveRuntimeParameters(const config::Node& node, DriveServerOptions& options);
/// The options as YAML (every field).
[[nodiscard]] std::string toYaml(const DriveServerOptions& options);

/// Validates one Twist command against \p options: returns an empty string when it may be
/// applied, else why not ("linear.x = 0.500 m/s exceeds max_speed 0.090 m/s").
[[nodiscard]] std::string checkTwist(const TwistMsg& twist, const DriveServerOptions& options);

/// The device side. Single-threaded: the owner calls process() from one loop (typically waiting
/// on a WaitSet it attached the server to, with the timeout process() returns).
class DriveServer {
 public:
  /// \p backend is not owned and must outlive the server. \p ns: namespace of the topics.
  /// \throws vsr::InvalidArgument for bad options or namespace, DdsError.
  DriveServer(const Participant& participant, robot::DriveBase& backend,
              const DriveServerOptions& options, std::string_view ns = "",
              EventHandler events = {});
  ~DriveServer();
  /// Attaches the command reader (data and status events) to \p waitset.
  void attach(WaitSet& waitset) const;
  /// Handles waiting commands and status changes, runs the watchdog, re-commands the backend and
  /// publishes DriveState when due. Returns the seconds until it needs to run again.
  double process();
  /// Stops the base now (e.g. at shutdown) and publishes the state.
  void stop(const std::string& reason);
  [[nodiscard]] const DriveServerOptions& options() const { return options_; }
  /// Changes the run-time fields (see readDriveRuntimeParameters); commandTimeout and
  /// requireDeadline must be unchanged. \throws vsr::InvalidArgument.
  void setOptions(const DriveServerOptions& options);
  [[nodiscard]] DriveReport report() const;
  [[nodiscard]] bool stopped() const { return !moving_; }

 private:
  using Clock = std::chrono::steady_clock;
  void handleStatuses();
  void handleCommand(const TwistMsg& twist, const SampleMeta& meta);
  void stopBase(const std::string& reason);
  void publishState();

  robot::DriveBase& backend_;
  DriveServerOptions options_;
  Topic<TwistMsg> cmdTopic_;
  Topic<DriveStateMsg> stateTopic_;
  Reader<TwistMsg> reader_;
  Writer<DriveStateMsg> writer_;
  std::unique_ptr<detail::CommandGate> gate_;  // writers, sample screening, counters

  bool moving_ = false;
  double v_ = 0.0;
  double w_ = 0.0;
  std::string stopReason_ = "no command yet";
  Clock::time_point lastCommand_;
  Clock::time_point lastBackend_;
  Clock::time_point lastState_;
  dds_time_t stopTime_ = 0;  // realtime of the last stop
  double commandLatency_ = 0.0;
};

/// Options of the controller-side drive client.
struct DdsDriveBaseOptions {
  std::string ns;  ///< Namespace of the drive's topics. Default empty.
  /// Deadline the command writer offers (s, 0.01 .. 10); must not exceed the server's
  /// commandTimeout, and the controller must command at least this often. Default 0.3.
  double commandDeadline = 0.3;
  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// robot::DriveBase over DDS (the controller side). Thread-safe.
class DdsDriveBase : public robot::DriveBase {
 public:
  /// \throws vsr::InvalidArgument, DdsError.
  explicit DdsDriveBase(const Participant& participant, const DdsDriveBaseOptions& options = {});
  /// Publishes a Twist (linear.x = v, angular.z = w); the server validates it.
  void command(double v, double w) override;
  /// Publishes a zero Twist.
  void stop() override;
  /// The latest DriveState as a BaseState (default-constructed, stopped, before the first).
  [[nodiscard]] robot::BaseState state() const override;
  /// The latest DriveState in full, if one arrived.
  [[nodiscard]] std::optional<DriveReport> report() const;
  /// Waits until a drive server matched the command writer and its state arrived.
  bool waitForServer(double timeoutSeconds) const;
  /// Whether a drive server is matched now.
  [[nodiscard]] bool connected() const;

 private:
  void poll() const;
  Topic<TwistMsg> cmdTopic_;
  Topic<DriveStateMsg> stateTopic_;
  Writer<TwistMsg> writer_;
  Reader<DriveStateMsg> reader_;
  mutable std::mutex mutex_;
  mutable std::optional<DriveReport> latest_;
};

/// DriveState message <-> DriveReport.
[[nodiscard]] DriveReport toDriveReport(const DriveStateMsg& msg);

}  // namespace vsr::transport
