// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/fresh_frame_camera.h"

#include <chrono>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::control {

void FreshFrameOptions::validate() const {
  if (!(maxAge >= 0.01 && maxAge <= 60.0)) {
    throw InvalidArgument("servo option max_frame_age = " + formatNumber(maxAge) +
                          " s is outside 0.01 .. 60 s");
  }
}

FreshFrameCamera::FreshFrameCamera(robot::StereoCamera& camera, const robot::Clock& clock,
                                   const FreshFrameOptions& options)
    : camera_(camera), clock_(clock), options_((options.validate(), options)) {}

bool FreshFrameCamera::grab(robot::StereoFrame& frame, double timeoutSeconds) {
  using Steady = std::chrono::steady_clock;
  const auto end = Steady::now() + std::chrono::duration_cast<Steady::duration>(
                                       std::chrono::duration<double>(timeoutSeconds));
  robot::StereoFrame f;
  for (;;) {
    const double left = std::chrono::duration<double>(end - Steady::now()).count();
    if (!camera_.grab(f, left > 0.0 ? left : 0.0)) return false;
    const double age = clock_.now() - f.time;
    if (age <= options_.maxAge) {
      lastAge_ = age;
      frame = std::move(f);
      return true;
    }
    ++stale_;
    lastStaleAge_ = age;
    if (left <= 0.0) return false;
  }
}

}  // namespace vsr::control
