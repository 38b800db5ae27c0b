// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-pantilt: the pan-tilt head as a DDS device.
//
//   vsr-pantilt [--backend kinematic|world] [--config pantilt.yaml] [--rate-timeout S]
//               [--world-namespace sim] [--world-timeout S] [--domain N] [--namespace NS]
//
// Subscribes to sensor_msgs/JointState commands on head/command (angles in `position` or rates
// in `velocity`, joints "pan" and "tilt"), enforces the joint and rate limits (commands beyond
// them are rejected, never applied), holds position when rate commands stop, and publishes
// sensor_msgs/JointState on head/joint_states and vsrover_msgs/HeadStatus (latched) on
// head/status. Run-time parameters on vsrover/pantilt/parameters.
//
// Backends: `kinematic` (default): an ideal head moving at its rate limit (limits in the
// config's `kinematic` section); `world`: the head of vsr-world's simulated rover (without an
// answer from it within --world-timeout the program exits with an error). A real head is an
// adapter implementing vsr::robot::PanTilt (libvsrover/devices).
#include <memory>
#include <optional>
#include <string>

#include "vsrover/devices/kinematic_pan_tilt.h"
#include "vsrover/devices/kinematic_yaml.h"
#include "vsrover/transport/device_program.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The pan-tilt head as a DDS device: JointState commands on head/command with "
      "joint and rate limits, JointState on head/joint_states, HeadStatus on head/status."};
  vsr::transport::ProgramOptions program;
  vsr::app::addProgramOptions(app, program);
  std::string backend = "kinematic";
  std::string config;
  vsr::transport::WorldBackendOptions world;
  std::optional<double> rateTimeout;
  app.add_option("--backend", backend, "kinematic (default) or world (vsr-world's head)")
      ->check(CLI::IsMember({"kinematic", "world"}));
  app.add_option("--config", config,
                 "YAML with sections 'pantilt' (limits, timeouts) and 'kinematic'");
  app.add_option("--rate-timeout", rateTimeout,
                 "rate commands older than this stop the head (s; default 0.3)");
  vsr::app::addWorldOptions(app, world);
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-pantilt", [&]() -> int {
    namespace tr = vsr::transport;
    const auto device = tr::DeviceProgram::start("vsr-pantilt", program);
    if (!device) return 0;  // --print-dds-config
    tr::PanTiltServerOptions options;
    vsr::devices::KinematicPanTiltOptions kinematic;
    if (auto s = tr::configSection(config, "pantilt")) tr::readPanTiltOptions(*s, options);
    if (auto s = tr::configSection(config, "kinematic")) {
      vsr::devices::readKinematicPanTiltOptions(*s, kinematic);
    }
    if (rateTimeout) options.rateTimeout = *rateTimeout;
    options.validate();

    std::unique_ptr<vsr::robot::PanTilt> head;
    if (backend == "world") {
      head = device->worldHead(world);
    } else {
      head = std::make_unique<vsr::devices::KinematicPanTilt>(kinematic);
    }
    device->serve(*head, options, backend);
    return 0;
  });
}
