// SPDX-License-Identifier: GPL-2.0-or-later
// Lockstep time for vsr-world (--lockstep): the world's clock drives every process.
//
// Per frame: the world renders the stereo pair at simulated time T, waits until the device
// processes' states (rt/<ns>/drive/state, rt/<ns>/head/joint_states) show time T, publishes the
// pair, and waits for the controller's answer: a vsrover_msgs/ServoStatus stamped with T (the
// capture time of the frame it processed), published by vsr-servo after it sent that frame's
// commands. It then waits until the drive command in the answer has reached the world's own
// drive (through vsr-drive), allows a short grace for the head command (through vsr-pantilt),
// and advances simulated time by one frame period, exactly as `vsr-sim run` steps the simulator
// between control cycles. So the loop runs as fast as the processes allow (faster or slower
// than real time) and each control cycle sees the world one frame period later, as in one
// process.
//
// Each wait is bounded on the wall clock: with no controller (not started yet, killed, or too
// slow), the world advances after `timeout`, i.e. at about one frame period per timeout, close
// to real time with the defaults. The device processes' watchdogs and command deadlines stay on
// the wall clock; lockstep keeps them fed because commands reach the world before it steps.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/waitset.h"

namespace vsr::worldapp {

/// Bounds of the lockstep waits (wall-clock seconds).
struct LockstepOptions {
  /// Wait at most this long for the controller's answer to a frame (0.01 .. 10). Default 0.2.
  double timeout = 0.2;
  /// Then at most this long for its drive command to reach the world's drive (0 .. 1).
  /// Default 0.02.
  double commandWait = 0.02;
  /// Then this long more for the head command, which has no echo to wait for (0 .. 0.1).
  /// Default 0.002.
  double grace = 0.002;
  /// Before publishing a frame, at most this long for the device processes' states to show the
  /// frame's time (0 .. 1). Default 0.05.
  double stateWait = 0.05;
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// The lockstep observers: the controller's status and the device processes' states, in the
/// controller's namespace.
class Lockstep {
 public:
  /// \throws vsr::InvalidArgument (options, namespace), transport::DdsError.
  Lockstep(const transport::Participant& participant, std::string_view controllerNs,
           const LockstepOptions& options);
  [[nodiscard]] const LockstepOptions& options() const { return options_; }
  /// Attaches the readers' data conditions to \p waitset (so waits end when samples arrive).
  void attach(transport::WaitSet& waitset) const;

  /// Takes waiting servo statuses; true when the latest one is stamped at or after \p time
  /// (its commanded speeds: answerV(), answerW()).
  bool answered(double time);
  [[nodiscard]] double answerV() const { return answerV_; }
  [[nodiscard]] double answerW() const { return answerW_; }

  /// Whether the drive state and the head joint states in the controller's namespace carry
  /// stamps at or after \p time (a topic with no publisher counts as up to date).
  bool statesAt(double time);

  /// Counters for the log (the world's loop keeps them).
  std::uint64_t answers = 0;   ///< Frames answered by the controller.
  std::uint64_t timeouts = 0;  ///< Frames the world advanced past without an answer.

 private:
  LockstepOptions options_;
  transport::Topic<transport::ServoStatusMsg> statusTopic_;
  transport::Topic<transport::DriveStateMsg> driveTopic_;
  transport::Topic<transport::JointStateMsg> headTopic_;
  transport::Reader<transport::ServoStatusMsg> status_;
  transport::Reader<transport::DriveStateMsg> drive_;
  transport::Reader<transport::JointStateMsg> head_;
  double latestStatus_ = -1e300;
  double latestDrive_ = -1e300;
  double latestHead_ = -1e300;
  double answerV_ = 0.0;
  double answerW_ = 0.0;
};

}  // namespace vsr::worldapp
