// SPDX-License-Identifier: GPL-2.0-or-later
// Private to devices/: the two steps the ideal (kinematic) devices share.
#pragma once

#include <algorithm>
#include <chrono>

namespace vsr::devices::detail {

/// \p current moved towards \p target by at most \p maxStep.
inline double approach(double current, double target, double maxStep) {
  if (target > current) return std::min(target, current + maxStep);
  return std::max(target, current - maxStep);
}

/// Seconds since \p last (clamped to 0 .. 1 s, so a stalled caller does not teleport the
/// device), and \p last set to now.
inline double elapsed(std::chrono::steady_clock::time_point& last) {
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - last).count();
  last = now;
  return std::clamp(dt, 0.0, 1.0);
}

}  // namespace vsr::devices::detail
