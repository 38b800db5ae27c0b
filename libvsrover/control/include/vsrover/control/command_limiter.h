// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Bounds and rate limits on every command the servo sends: forward speed, turn rate and head
/// rates are clipped to their bounds and may change by at most an acceleration times the time
/// since the last command. Nothing is clipped silently: the result says which limit acted.
#pragma once

#include <string>

namespace vsr::control {

/// The limits. Defaults suit the Marsokhod (paper: 7-10 cm/s; the simulator's base allows
/// 9 cm/s and 0.25 rad/s).
struct CommandLimits {
  double maxSpeed = 0.09;     ///< |v| bound (m/s, > 0). Default 0.09.
  double maxTurnRate = 0.25;  ///< |w| bound (rad/s, > 0). Default 0.25.
  double maxAccel = 0.1;      ///< |dv/dt| bound (m/s^2, > 0). Default 0.1.
  double maxTurnAccel = 0.5;  ///< |dw/dt| bound (rad/s^2, > 0). Default 0.5.
  double maxHeadRate = 1.0;   ///< |pan rate|, |tilt rate| bound (rad/s, > 0). Default 1.
  double maxHeadAccel = 8.0;  ///< Head rate change bound (rad/s^2, > 0). Default 8.

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// One set of commands.
struct Commands {
  double v = 0.0;         ///< m/s
  double w = 0.0;         ///< rad/s
  double panRate = 0.0;   ///< rad/s
  double tiltRate = 0.0;  ///< rad/s
};

/// Which limits acted on a command.
struct LimitReport {
  bool speed = false;  ///< v clipped to maxSpeed.
  bool turn = false;   ///< w clipped to maxTurnRate.
  bool accel = false;  ///< v or w slew-limited.
  bool head = false;   ///< A head rate clipped or slew-limited.
  [[nodiscard]] bool any() const { return speed || turn || accel || head; }
  /// "speed,turn,accel,head" of those that acted ("" when none).
  [[nodiscard]] std::string describe() const;
};

/// Applies the limits, remembering the last command sent. Not thread-safe.
class CommandLimiter {
 public:
  /// \throws vsr::InvalidArgument for invalid limits.
  explicit CommandLimiter(const CommandLimits& limits = {});
  [[nodiscard]] const CommandLimits& limits() const { return limits_; }

  /// Limits \p wanted at \p time (s); the slew limits use the time since the last call
  /// (none on the first call). \p report receives what acted.
  [[nodiscard]] Commands apply(const Commands& wanted, double time, LimitReport& report);
  /// Forgets the base's last command (after a stop: the next command starts from rest).
  void baseStopped();
  /// The last command returned.
  [[nodiscard]] const Commands& last() const { return last_; }

 private:
  CommandLimits limits_;
  Commands last_;
  double lastTime_ = 0.0;
  bool first_ = true;
};

}  // namespace vsr::control
