// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Angle units. The library computes in radians; options, reports and YAML files that people read
/// and write use degrees where the name says so (`pan_offset_deg`, `roll_deg`). One pair of
/// constants for the conversion, instead of one per file.
#pragma once

#include <numbers>

namespace vsr {

/// Radians per degree: `angleDeg * kRadPerDeg` is in radians.
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// Degrees per radian: `angle * kDegPerRad` is in degrees.
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// \p degrees in radians.
[[nodiscard]] constexpr double radians(double degrees) {
  return degrees * kRadPerDeg;
}
/// \p radians in degrees.
[[nodiscard]] constexpr double degrees(double radians) {
  return radians * kDegPerRad;
}

}  // namespace vsr
