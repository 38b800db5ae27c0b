// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The small interfaces that separate the vision-based controller from the hardware. The
/// simulator (sim/), the DDS clients (transport/) and adapters for real rovers implement them;
/// the control layer uses only these, so the same controller runs in one process
/// (`vsr-sim run`) or across processes (`vsr-launch`) unchanged.
///
/// Threading: an implementation may be called from one control thread; it must not block longer
/// than the timeout a method takes. Commands are fire-and-forget (the device applies limits and
/// its own watchdog); state queries return the latest known state without waiting.
#pragma once

#include <optional>

#include "vsrover/robot/state.h"

namespace vsr::robot {

/// A time source: simulated time in the simulator, the system clock on a rover.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Seconds since an arbitrary epoch, monotonic.
  [[nodiscard]] virtual double now() const = 0;
};

/// The stereo camera pair.
class StereoCamera {
 public:
  virtual ~StereoCamera() = default;
  /// Intrinsics and baseline.
  [[nodiscard]] virtual CameraModel model() const = 0;
  /// Waits up to \p timeoutSeconds for a frame newer than the last one returned and fills
  /// \p frame. Returns false on timeout (the caller treats it as a dropped frame).
  virtual bool grab(StereoFrame& frame, double timeoutSeconds) = 0;
};

/// The pan-tilt head.
class PanTilt {
 public:
  virtual ~PanTilt() = default;
  [[nodiscard]] virtual HeadLimits limits() const = 0;
  /// Moves towards the angles at the head's own rate limit.
  virtual void commandAngles(double pan, double tilt) = 0;
  /// Moves at the rates until the next command (the head holds position when commands stop).
  virtual void commandRates(double panRate, double tiltRate) = 0;
  [[nodiscard]] virtual HeadState state() const = 0;
};

/// The skid-steer base.
class DriveBase {
 public:
  virtual ~DriveBase() = default;
  /// Forward speed (m/s) and turn rate (rad/s); the base enforces its limits and stops when
  /// commands stop arriving (its watchdog).
  virtual void command(double v, double w) = 0;
  /// Stops now.
  virtual void stop() = 0;
  [[nodiscard]] virtual BaseState state() const = 0;
};

/// Chassis attitude, if the rover has a sensor for it.
class AttitudeSensor {
 public:
  virtual ~AttitudeSensor() = default;
  /// The latest attitude, or std::nullopt when none has been measured yet.
  [[nodiscard]] virtual std::optional<Attitude> attitude() const = 0;
};

/// The set of devices a controller drives; pointers are not owned and may be null where a rover
/// lacks the device (no attitude sensor).
struct Devices {
  Clock* clock = nullptr;
  StereoCamera* camera = nullptr;
  PanTilt* head = nullptr;
  DriveBase* base = nullptr;
  AttitudeSensor* attitude = nullptr;
};

}  // namespace vsr::robot
