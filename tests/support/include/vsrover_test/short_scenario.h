// SPDX-License-Identifier: GPL-2.0-or-later
// A short approach for the simulated rover's tests (the simrover unit tests, the closed-loop
// suite): a textured ledge 5.5 m ahead on gravel.
#pragma once

#include <string>

namespace vsr::test {

inline std::string shortScenarioYaml(double distance = 5.5, const std::string& extraRocks = "") {
  return "name: short-ledge\n"
         "description: \"A ledge a few metres ahead on gently rolling gravel (closed-loop "
         "test).\"\n"
         "seed: 11\n"
         "terrain:\n"
         "  origin: [-4, -8]\n"
         "  size: [" +
         std::to_string(distance + 10.0) +
         ", 16]\n"
         "  spacing: 0.25\n"
         "  rolling: [{amplitude: 0.04, wavelength: 5}]\n" +
         (extraRocks.empty() ? std::string() : "  rocks: [" + extraRocks + "]\n") +
         "ground: {texture: {file: gravel.png}, texel_m: 0.005}\n"
         "features:\n"
         "  - name: ledge\n"
         "    shape: box\n"
         "    position: [" +
         std::to_string(distance + 0.6) +
         ", 0.2]\n"
         "    yaw_deg: 180\n"
         "    size: [1.2, 2.4, 0.8]\n"
         "    relief: 0.04\n"
         "    texture: {file: gravel.png, contrast: 1.2, seed: 3}\n"
         "    texel_m: 0.003\n"
         "target: {feature: ledge, point: [0.2, 0.45]}\n"
         "rover:\n"
         "  start: {x: 0, y: 0, yaw_deg: 4}\n"
         "route: {speed: 0.07, stop_distance: 2.0, max_time_s: 300}\n";
}

}  // namespace vsr::test
