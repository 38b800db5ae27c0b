// SPDX-License-Identifier: GPL-2.0-or-later
// The PNG figures of a closed-loop run (private to the closed-loop library).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/report/rgb_image.h"
#include "vsrover/simrover/telemetry.h"

namespace vsr::simrover {

struct PlotContext {
  std::string title;
  Point2d desired;  // where the gaze servo puts the feature (px)
  int width = 640;
  int height = 480;
  double minScore = 0.65;
  double weakScore = 0.72;
  double stopDistance = 2.0;
};

/// trajectory.png (the map), correlation.png, range.png, image_track.png, commands.png.
void writePlots(const std::filesystem::path& dir, const PlotContext& c,
                const std::vector<TelemetryRow>& rows, const report::RgbImage& map);

}  // namespace vsr::simrover
