// SPDX-License-Identifier: GPL-2.0-or-later
// The output folder of a closed-loop run (RunOptions::out; the list is in closed_loop.h).
#pragma once

#include <functional>
#include <vector>

#include "plots.h"

#include "vsrover/report/rgb_image.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/closed_loop.h"
#include "vsrover/stereo/calibrate.h"

namespace vsr::simrover {

/// What a finished run leaves for its outputs (references into the runner).
struct RunRecord {
  const sim::Scenario& scenario;
  const RunOptions& options;  ///< out: the folder; plots: whether to draw the figures.
  const StereoCalibration& calibration;
  const RunSummary& summary;
  const std::vector<TelemetryRow>& rows;
};

/// Writes summary.json, telemetry.csv, options.yaml, calibration.yaml and report.md into
/// run.options.out (created), and with run.options.plots the figures, on \p plot and the scene
/// map that \p map renders (called only then). \throws vsr::IoError.
void writeRunOutputs(const RunRecord& run, const PlotContext& plot,
                     const std::function<report::RgbImage()>& map);

}  // namespace vsr::simrover
