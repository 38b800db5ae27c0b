// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Stale frames never reach the controller: FreshFrameCamera wraps the rover's camera and
/// passes on only frames captured at most maxAge before the controller's clock. A frame that
/// arrives later (a delayed camera process, a camera that resumes after a stall and sends what
/// it had buffered) is dropped and counted; grab() keeps waiting for a fresh one within its
/// timeout, so to the controller a stale frame is a dropped frame: VisualServo keeps its last
/// command for at most max_dropped_frames - 1 cycles and then stops the base, and the head,
/// which gets no rate command, holds (the pan-tilt's rate timeout). When fresh frames come
/// again the controller continues.
#pragma once

#include <cstdint>

#include "vsrover/robot/interfaces.h"

namespace vsr::control {

/// Options of FreshFrameCamera.
struct FreshFrameOptions {
  /// Oldest frame passed on: clock time minus capture time (s, 0.01 .. 60). Default 0.3, the
  /// drive's command deadline: an image older than a command the drive would still accept.
  double maxAge = 0.3;
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// A robot::StereoCamera that refuses stale frames (see the file comment). Not thread-safe.
class FreshFrameCamera : public robot::StereoCamera {
 public:
  /// \p camera and \p clock (the controller's) must outlive this. \throws vsr::InvalidArgument.
  FreshFrameCamera(robot::StereoCamera& camera, const robot::Clock& clock,
                   const FreshFrameOptions& options = {});
  [[nodiscard]] robot::CameraModel model() const override { return camera_.model(); }
  /// Waits up to \p timeoutSeconds for a fresh frame (stale ones are dropped meanwhile).
  bool grab(robot::StereoFrame& frame, double timeoutSeconds) override;
  /// Frames dropped as stale since construction.
  [[nodiscard]] std::uint64_t stale() const { return stale_; }
  /// Age of the last stale frame (s; 0 before the first).
  [[nodiscard]] double lastStaleAge() const { return lastStaleAge_; }
  /// Age of the last frame passed on (s).
  [[nodiscard]] double lastAge() const { return lastAge_; }
  [[nodiscard]] const FreshFrameOptions& options() const { return options_; }

 private:
  robot::StereoCamera& camera_;
  const robot::Clock& clock_;
  FreshFrameOptions options_;
  std::uint64_t stale_ = 0;
  double lastStaleAge_ = 0.0;
  double lastAge_ = 0.0;
};

}  // namespace vsr::control
