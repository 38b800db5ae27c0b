// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The supervisor: an explicit state machine over the servo's cycle, with every transition
/// logged with its reason.
///
/// \verbatim
///   idle --designate--> designated --(first cycle)--> fixating --(centred, range known,
///   approach commanded)--> approaching --(within stopping distance)--> arrived
///   approaching/fixating/reacquired --(tracker lost)--> lost --> searching
///   searching --(tracker re-acquired)--> reacquired --(centred again)--> approaching
///                                                   (or fixating when no approach is commanded)
///   any active state --(refused designation, search timeout, time limit, too many losses,
///                       abort())--> aborted
/// \endverbatim
///
/// The supervisor decides; the servo (servo.h) acts: the base moves only in `approaching`
/// (lost, searching and reacquired stop it), the head fixates in every tracked state and follows
/// the search pattern in `searching`.
#pragma once

#include <string>
#include <vector>

namespace vsr::control {

/// States of the supervisor.
enum class SupervisorState {
  kIdle,         ///< Nothing designated.
  kDesignated,   ///< The operator designated a feature (this cycle).
  kFixating,     ///< Centring the feature; waits for range and the approach command.
  kApproaching,  ///< Driving to it.
  kArrived,      ///< Within stopping distance, base stopped (final).
  kLost,         ///< The tracker lost the target this cycle: the base stops.
  kSearching,    ///< Expanding search pattern with the head.
  kReacquired,   ///< Found again; re-centring before driving on.
  kAborted,      ///< Gave up (final); the reason is in the transition log.
};

/// "idle", "designated", "fixating", "approaching", "arrived", "lost", "searching",
/// "reacquired", "aborted".
std::string supervisorStateName(SupervisorState s);

/// One logged transition.
struct Transition {
  double time = 0.0;  ///< s (robot clock)
  long cycle = 0;     ///< Servo cycle number.
  SupervisorState from = SupervisorState::kIdle;
  SupervisorState to = SupervisorState::kIdle;
  std::string reason;
};

/// Thresholds and timeouts of the supervisor.
struct SupervisorOptions {
  /// Fixation is reached when the gaze error is at most this (full-resolution pixels) for
  /// fixateCycles cycles in a row. Default 5 (one 128x120 pixel).
  double fixateTolerancePx = 5.0;
  /// Default 3.
  int fixateCycles = 3;
  /// Give up when fixation is not reached within this many seconds (> 0). Default 30.
  double fixateTimeout = 30.0;
  /// Start the approach as soon as the feature is fixated and ranged (the operator's drive
  /// command given with the designation). Default true.
  bool autoApproach = true;
  /// Give up when the search has not re-acquired the target within this many seconds (> 0).
  /// Default 90.
  double searchTimeout = 90.0;
  /// Give up after this many losses (>= 1). Default 20.
  int maxLosses = 20;
  /// Give up after this much time since designation (s, > 0). Default 3600.
  double maxTime = 3600.0;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// What the supervisor observes in one cycle.
struct SupervisorInput {
  double time = 0.0;
  long cycle = 0;
  bool tracking = false;     ///< The tracker has the target (tracking or weak).
  bool lost = false;         ///< The tracker is lost or searching.
  double gazeErrorPx = 0.0;  ///< Fixation error (full-resolution pixels).
  bool haveRange = false;    ///< A range is known.
  bool stop = false;         ///< The drive law says: within stopping distance.
  std::string stopReason;    ///< Its reason.
};

/// The state machine. Not thread-safe.
class Supervisor {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit Supervisor(const SupervisorOptions& options = {});

  [[nodiscard]] SupervisorState state() const { return state_; }
  [[nodiscard]] const SupervisorOptions& options() const { return options_; }
  [[nodiscard]] const std::vector<Transition>& transitions() const { return log_; }
  /// Whether the state is final (arrived or aborted).
  [[nodiscard]] bool finished() const;
  /// Number of losses and of re-acquisitions so far.
  [[nodiscard]] int losses() const { return losses_; }
  [[nodiscard]] int reacquisitions() const { return reacquisitions_; }

  /// The operator designated a feature (accepted by the tracker): idle/any -> designated.
  void designate(double time, long cycle, const std::string& what);
  /// The designation was refused: -> aborted.
  void refuse(double time, long cycle, const std::string& why);
  /// The operator's drive command: fixating/reacquired proceed to approaching once centred.
  void approach(double time, long cycle);
  /// Abort now (operator, fault); no-op in a final state.
  void abort(double time, long cycle, const std::string& why);
  /// One cycle of observations; returns the state after it.
  SupervisorState update(const SupervisorInput& in);

 private:
  void go(SupervisorState to, double time, long cycle, const std::string& reason);
  SupervisorOptions options_;
  SupervisorState state_ = SupervisorState::kIdle;
  std::vector<Transition> log_;
  bool approachCommanded_ = false;
  double designatedAt_ = 0.0;
  double stateSince_ = 0.0;
  int centredCycles_ = 0;
  int losses_ = 0;
  int reacquisitions_ = 0;
};

}  // namespace vsr::control
