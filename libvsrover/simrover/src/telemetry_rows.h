// SPDX-License-Identifier: GPL-2.0-or-later
// The closed loop's telemetry (telemetry.h): a row from one control cycle and the ground truth
// of its frame, and telemetry.csv.
#pragma once

#include <filesystem>
#include <vector>

#include "vsrover/control/servo.h"
#include "vsrover/core/geometry.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/simrover/telemetry.h"

namespace vsr::simrover {

/// The row of cycle \p rec, whose frame's ground truth is \p t; \p desired: where the gaze servo
/// puts the feature (px), for the fixation error.
[[nodiscard]] TelemetryRow telemetryRow(const control::CycleRecord& rec, const sim::Truth& t,
                                        const Point2d& desired);

/// Writes \p rows as CSV (one line per row, 5 decimals). \throws vsr::IoError.
void writeTelemetryCsv(const std::filesystem::path& file, const std::vector<TelemetryRow>& rows);

}  // namespace vsr::simrover
