// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The one recipe for calibrating the simulated stereo cameras for the controller's range
/// correlator: a simulated twelve-target capture set (target points at the image centre, so the
/// correlator's window fits the board) fitted by vsr::calibrate(). `vsr-sim run` and
/// `vsr-sim batch` calibrate with it before their runs, vsr-launch writes its result for
/// vsr-servo, and the tests use it; so every simulated traverse sees the same calibration.
#pragma once

#include <cstdint>
#include <filesystem>

#include "vsrover/core/data_path.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/stereo/calibrate.h"
#include "vsrover/stereo/range_correlator.h"

namespace vsr::simrover {

/// Renders a simulated twelve-target capture set with the cameras of \p cameras (textures
/// found through \p data; the board poses drawn from \p seed) and calibrates it for the
/// correlator settings \p correlator (the controller's control::ServoOptions::range).
///
/// The capture images go to \p scratch, which is emptied first and removed afterwards (also
/// when the calibration throws); empty (the default): a fresh folder under the system's
/// temporary directory.
/// \throws what sim::writeCaptureSet() and vsr::calibrate() throw.
CalibrationResult calibrateSimCameras(const sim::SimulatorOptions& cameras, const DataPath& data,
                                      const RangeCorrelatorOptions& correlator,
                                      std::uint64_t seed = 1,
                                      const std::filesystem::path& scratch = {});

}  // namespace vsr::simrover
