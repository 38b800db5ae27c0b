// SPDX-License-Identifier: GPL-2.0-or-later
#include "command_lines.h"

#include "format.h"

namespace vsr::launch {

std::string worldNamespace(const std::string& ns) {
  return ns.empty() ? "sim" : ns + "/sim";
}

CommandLines commandLines(const LaunchOptions& options, const RunFolder& folder, double period) {
  const std::string worldNs = worldNamespace(options.ns);
  CommandLines c;
  c.world = {options.scenario.string(),
             "--namespace",
             worldNs,
             "--public-namespace",
             options.ns,
             "--camera-rate",
             formatFixedOr(1.0 / period, 6, "n/a")};
  if (options.time == TimeMode::kLockstep) {
    c.world.insert(c.world.end(), {"--lockstep", "--lockstep-timeout",
                                   formatFixedOr(options.lockstepTimeout, 3, "n/a")});
  } else {
    c.world.insert(c.world.end(), {"--time-scale", formatFixedOr(options.timeScale, 6, "n/a")});
  }
  c.camera = {"--backend", "world", "--world-namespace", worldNs, "--namespace", options.ns};
  c.devices = c.camera;
  c.devices.insert(c.devices.end(), folder.deviceConfig.begin(), folder.deviceConfig.end());
  c.servo = {"--calib",        folder.calibration.string(),
             "--preset",       options.preset,
             "--use-sim-time", "--namespace",
             options.ns};
  if (!options.config.empty()) c.servo.insert(c.servo.end(), {"--config", options.config.string()});
  if (options.maxDesignationAge >= 0.0) {
    c.servo.insert(c.servo.end(),
                   {"--max-designation-age", formatFixedOr(options.maxDesignationAge, 3, "n/a")});
  }
  return c;
}

}  // namespace vsr::launch
