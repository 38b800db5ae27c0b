// SPDX-License-Identifier: GPL-2.0-or-later
// The command line of each process of the set (Children adds --domain and --log-level).
#pragma once

#include <string>
#include <vector>

#include "launch.h"
#include "preparation.h"

namespace vsr::launch {

/// The world's namespace for the controller's \p ns: NS/sim ("sim" without one).
[[nodiscard]] std::string worldNamespace(const std::string& ns);

/// Arguments of each program.
struct CommandLines {
  std::vector<std::string> world;    ///< vsr-world: the scenario, camera rate, time mode.
  std::vector<std::string> devices;  ///< vsr-drive and vsr-pantilt: the world backend.
  std::vector<std::string> camera;   ///< vsr-camera: the world backend.
  std::vector<std::string> servo;    ///< vsr-servo: calibration, preset, simulated time.
};

/// The set's command lines: cameras at one frame per control \p period (s).
[[nodiscard]] CommandLines commandLines(const LaunchOptions& options, const RunFolder& folder,
                                        double period);

}  // namespace vsr::launch
