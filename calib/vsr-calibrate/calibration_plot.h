// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The Figure-4-like picture of a calibration: disparity vs distance with the fitted curves,
/// range residuals (fit and leave-one-out), the roll search and the range sigma.
#pragma once

#include <filesystem>

#include "vsrover/stereo/calibrate.h"

namespace vsr::calib {

/// Writes the calibration figure of \p result as a PNG (vsr::IoError when it cannot be written).
void saveCalibrationPlot(const CalibrationResult& result, const std::filesystem::path& png);

/// Writes the per-target numbers as CSV: name, distance_m, disparity_px, vertical_px, score,
/// margin, then for each model <model>_range_m, <model>_error_m, <model>_loo_error_m (nan where
/// there is none). \throws vsr::IoError naming the file.
void saveCalibrationCsv(const CalibrationResult& result, const std::filesystem::path& csv);

}  // namespace vsr::calib
