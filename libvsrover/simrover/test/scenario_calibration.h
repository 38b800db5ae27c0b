// SPDX-License-Identifier: GPL-2.0-or-later
// The shipped scenarios and their cameras' calibration for the tests that run the controller on
// the simulated rover: in this process (simrover_node_test) and across processes (tests/servo,
// which saves the calibration for vsr-servo). The calibration is simrover's one recipe for the
// default controller's range correlator, computed once per scenario and test process (it renders
// and fits a capture set: about a second).
#pragma once

#include <map>
#include <string>

#include "vsrover/control/servo.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/sim_calibration.h"

namespace vsr::simtest {

/// The path of the shipped scenario \p name ("ledge_8m.yaml"); VSR_SCENARIO_DIR comes from the
/// build.
inline std::string scenarioFile(const std::string& name) {
  return std::string(VSR_SCENARIO_DIR) + "/" + name;
}

/// The default controller's calibration of \p s's cameras (computed on first use per scenario).
inline const StereoCalibration& calibrationFor(const sim::Scenario& s) {
  static std::map<std::string, StereoCalibration> done;
  auto it = done.find(s.name);
  if (it == done.end()) {
    it = done.emplace(s.name,
                      simrover::calibrateSimCameras(
                          s.sim, s.dataPath, control::ServoOptions::preset("default").range, s.seed)
                          .calibration)
             .first;
  }
  return it->second;
}

}  // namespace vsr::simtest
