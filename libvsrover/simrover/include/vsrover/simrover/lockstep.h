// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Lockstep time for a simulated world served over DDS (`vsr-world --lockstep`): the world's
/// clock drives every process.
///
/// Per frame: the world renders the stereo pair at simulated time T, waits until the device
/// processes' states (rt/<ns>/drive/state, rt/<ns>/head/joint_states) show time T, publishes the
/// pair, and waits for the controller's answer: a vsrover_msgs/ServoStatus stamped with T (the
/// capture time of the frame it processed), published by vsr-servo after it sent that frame's
/// commands. It then waits until the drive command in the answer has reached the world's own
/// drive (through vsr-drive), allows a short grace for the head command (through vsr-pantilt),
/// and advances simulated time by one frame period, exactly as `vsr-sim run` steps the simulator
/// between control cycles. So the loop runs as fast as the processes allow (faster or slower
/// than real time) and each control cycle sees the world one frame period later, as in one
/// process.
///
/// Each wait is bounded on the wall clock: with no controller (not started yet, killed, or too
/// slow), the world advances after `timeout`, i.e. at about one frame period per timeout, close
/// to real time with the defaults. The device processes' watchdogs and command deadlines stay on
/// the wall clock; lockstep keeps them fed because commands reach the world before it steps.
///
/// Lockstep holds that sequence; the world's loop owns the simulator, the device servers and the
/// publishing, and does what poll() says:
/// \code
///   render(); lockstep.advanced();                 // the first frame
///   while (running) {
///     drive.process(); pantilt.process();
///     const LockstepStep next = lockstep.poll(sim.time(), drive);
///     if (next.action == LockstepAction::kPublishFrame) { publish(); lockstep.framePublished(); }
///     if (next.action == LockstepAction::kAdvance) { sim.step(period); render();
///     lockstep.advanced(); } if (next.wait > 0) waitset.wait(next.wait);  //
///     Lockstep::attach(waitset) first
///   }
/// \endcode
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>

#include "vsrover/transport/drive.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/waitset.h"

namespace vsr::simrover {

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

/// What the world does after a Lockstep::poll().
enum class LockstepAction {
  kWait,          ///< Nothing yet: wait for samples (at most LockstepStep::wait), poll again.
  kPublishFrame,  ///< Publish the rendered pair now, then call Lockstep::framePublished().
  kAdvance,       ///< Step one frame period, render the next pair, then call Lockstep::advanced().
};

/// The answer of Lockstep::poll().
struct LockstepStep {
  LockstepAction action = LockstepAction::kWait;
  /// With kWait: how long (wall-clock s) until the current wait ends; 0: poll again at once.
  double wait = 0.0;
};

/// The world's side of lockstep: the controller's status and the device processes' states in
/// the controller's namespace, and where the world is in the frame's sequence.
class Lockstep {
 public:
  /// \throws vsr::InvalidArgument (options, namespace), transport::DdsError.
  Lockstep(const transport::Participant& participant, std::string_view controllerNs,
           const LockstepOptions& options);
  [[nodiscard]] const LockstepOptions& options() const { return options_; }
  /// Attaches the readers' data conditions to \p waitset (so waits end when samples arrive).
  void attach(transport::WaitSet& waitset) const;

  /// One pass of the world's loop at simulated time \p time (the rendered frame's): takes every
  /// waiting sample (a waiting sample keeps a WaitSet triggered) and says what to do next.
  /// \p drive is the world's own drive server: its command in force is the answer's echo.
  LockstepStep poll(double time, const transport::DriveServer& drive);
  /// The frame poll() asked for was published: wait for the controller's answer.
  void framePublished();
  /// Simulated time advanced and the next pair is rendered (also after the first render):
  /// wait for the device processes' states to show its time.
  void advanced();

  /// Frames the controller answered.
  [[nodiscard]] std::uint64_t answers() const { return answers_; }
  /// Frames the world advanced past without an answer (after LockstepOptions::timeout).
  [[nodiscard]] std::uint64_t timeouts() const { return timeouts_; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class Phase { kStates, kAnswer, kCommand, kGrace };

  // Takes waiting servo statuses; true when the latest one is stamped at or after `time`.
  bool answered(double time);
  // Whether the drive state and the head joint states carry stamps at or after `time` (a topic
  // with no publisher counts as up to date).
  bool statesAt(double time);
  void enter(Phase phase);
  [[nodiscard]] double inPhase() const;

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
  double answerV_ = 0.0;  // The answer's commanded speeds.
  double answerW_ = 0.0;
  Phase phase_ = Phase::kStates;
  Clock::time_point phaseStart_ = Clock::now();
  std::uint64_t answers_ = 0;
  std::uint64_t timeouts_ = 0;
};

}  // namespace vsr::simrover
