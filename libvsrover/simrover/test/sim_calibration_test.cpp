// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated cameras' calibration: the fitted range model matches the ideal pinhole pair, and
// the capture images never outlive the call (also when the calibration throws).
#include "vsrover/simrover/sim_calibration.h"

#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/sim/capture.h"
#include "vsrover/sim/scenario.h"
#include "vsrover_test/short_scenario.h"

namespace vsr::simrover {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("vsr_simrover_test_" + name + "_" + std::to_string(::getpid()));
}

TEST(SimCalibration, MatchesThePinholeCamerasAndLeavesNoImages) {
  const sim::Scenario s = sim::parseScenario(test::shortScenarioYaml(), "short.yaml");
  // A scratch folder left by an interrupted calibration is taken over, and goes with its files.
  const std::filesystem::path dir = scratch("calib");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "left_99.png") << "not an image\n";
  const CalibrationResult r =
      calibrateSimCameras(s.sim, s.dataPath, RangeCorrelatorOptions{}, s.seed, dir);
  EXPECT_FALSE(std::filesystem::exists(dir));
  // The simulated cameras are ideal and parallel: d = f B / Z with f = 320 / tan(14 deg).
  const RangeModel& m = r.calibration.model();
  const double fB = 320.0 / std::tan(14.0 * 3.14159265358979 / 180.0) * 0.25;
  for (double z : {2.0, 4.0, 8.0}) {
    EXPECT_NEAR(m.rangeAt(fB / z), z, 0.02 * z) << "at " << z << " m";
  }
  EXPECT_NEAR(r.calibration.rollDeg, 0.0, 0.1);
  // Twelve near boards and a distant one (the roll), as the capture set's defaults say.
  const sim::CaptureOptions capture;
  EXPECT_EQ(r.targets.size(), static_cast<std::size_t>(capture.targets + capture.distantTargets));
}

TEST(SimCalibration, TheScratchFolderGoesAlsoWhenTheCalibrationThrows) {
  const sim::Scenario s = sim::parseScenario(test::shortScenarioYaml(), "short.yaml");
  const std::filesystem::path dir = scratch("throws");
  RangeCorrelatorOptions bad;
  bad.minScore = 0.2;  // outside [0.5, 1]: vsr::calibrate() refuses it after the capture
  EXPECT_THROW(calibrateSimCameras(s.sim, s.dataPath, bad, 1, dir), InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace vsr::simrover
