// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The stereo calibration of a simulated scenario's cameras for the controller's range
/// correlator, made as `vsr-sim run` makes it for itself: a simulated twelve-target capture set
/// (target points at the image centre, the scenario's seed) fitted by vsr::calibrate().
/// vsr-launch writes it for vsr-servo; the tests use it too.
#pragma once

#include <filesystem>

#include "vsrover/sim/scenario.h"
#include "vsrover/stereo/calibration.h"
#include "vsrover/stereo/range_correlator.h"

namespace vsr::servoapp {

/// Renders the capture set into \p scratch (created, and removed afterwards) and calibrates it.
/// \throws what sim::writeCaptureSet() and vsr::calibrate() throw.
StereoCalibration calibrateScenario(const sim::Scenario& scenario,
                                    const RangeCorrelatorOptions& correlator,
                                    const std::filesystem::path& scratch);

}  // namespace vsr::servoapp
