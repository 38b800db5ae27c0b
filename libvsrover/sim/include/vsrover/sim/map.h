// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A top-down map of a scenario: shaded terrain, rocks, features (the target in red,
/// distractors in orange), the rover's path and its footprint at the start and the end.
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "vsrover/report/rgb_image.h"
#include "vsrover/sim/rover.h"
#include "vsrover/sim/world.h"

namespace vsr::sim {

/// Map settings.
struct MapOptions {
  int maxSide = 900;          ///< Longer side of the picture in pixels (100 .. 4000). Default 900.
  double margin = 3.0;        ///< Metres around the path and features (>= 0). Default 3.
  bool wholeTerrain = false;  ///< Show the whole terrain instead of the region of interest.

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Renders the map. \p path: body positions (world x, y); \p start and \p end: chassis states
/// drawn as footprints (\p drive gives the rover's size); \p target: the designated point;
/// \p targetFeature: its feature index (-1: none).
report::RgbImage renderMap(const World& world, const std::vector<Eigen::Vector2d>& path,
                           const ChassisState& start, const ChassisState& end,
                           const DriveOptions& drive, const Eigen::Vector3d& target,
                           int targetFeature, const MapOptions& options = {});

}  // namespace vsr::sim
