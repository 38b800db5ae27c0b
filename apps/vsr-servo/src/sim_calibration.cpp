// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_servo/sim_calibration.h"

#include "vsrover/sim/capture.h"
#include "vsrover/stereo/calibrate.h"
#include "vsrover/stereo/capture_set.h"

namespace vsr::servoapp {

StereoCalibration calibrateScenario(const sim::Scenario& scenario,
                                    const RangeCorrelatorOptions& correlator,
                                    const std::filesystem::path& scratch) {
  std::filesystem::remove_all(scratch);
  struct Cleanup {
    const std::filesystem::path& dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{scratch};
  sim::CaptureOptions capture;
  capture.maxOffsetPixels = 0.0;  // target points at the centre: the correlator's window fits the board
  capture.seed = scenario.seed;
  sim::writeCaptureSet(scratch, capture, scenario.sim, scenario.dataPath);
  CalibrationOptions o;
  o.correlator = correlator;
  return calibrate(loadCaptureSet(scratch), o).calibration;
}

}  // namespace vsr::servoapp
