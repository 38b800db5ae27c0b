// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-drive: the skid-steer base as a DDS device.
//
//   vsr-drive [--backend kinematic|world] [--config drive.yaml] [--max-speed V]
//             [--max-turn-rate W] [--command-timeout S] [--accept-any-writer]
//             [--world-namespace sim] [--world-timeout S] [--domain N] [--namespace NS]
//
// Subscribes to geometry_msgs/Twist on cmd_vel, enforces the limits (out-of-range commands are
// rejected, never applied) and the watchdog (the base stops within the command timeout when
// commands stop or the commander disappears, and moves again only on fresh commands), and
// publishes vsrover_msgs/DriveState on drive/state. Run-time parameters arrive on
// vsrover/drive/parameters (docs/topics.md).
//
// Backends: `kinematic` (default) is an ideal base with limited acceleration, for running the
// drive on its own; `world` drives the simulated rover of vsr-world (through its DDS drive in
// the world's namespace; without an answer from it within --world-timeout the program exits
// with an error instead of taking commands it cannot carry out). A real base is an adapter
// implementing vsr::robot::DriveBase (libvsrover/devices), used instead of these two here.
#include <memory>
#include <optional>
#include <string>

#include "vsrover/devices/kinematic_drive.h"
#include "vsrover/devices/kinematic_yaml.h"
#include "vsrover/transport/device_program.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The drive base as a DDS device: Twist commands on cmd_vel with limits and a "
      "watchdog, DriveState on drive/state."};
  vsr::transport::ProgramOptions program;
  vsr::app::addProgramOptions(app, program);
  std::string backend = "kinematic";
  std::string config;
  vsr::transport::WorldBackendOptions world;
  std::optional<double> maxSpeed, maxTurnRate, timeout;
  bool anyWriter = false;
  app.add_option("--backend", backend, "kinematic (default) or world (vsr-world's rover)")
      ->check(CLI::IsMember({"kinematic", "world"}));
  app.add_option("--config", config,
                 "YAML with sections 'drive' (limits, watchdog) and 'kinematic'");
  app.add_option("--max-speed", maxSpeed, "|v| limit (m/s; default 0.09)");
  app.add_option("--max-turn-rate", maxTurnRate, "|w| limit (rad/s; default 0.25)");
  app.add_option("--command-timeout", timeout, "watchdog and required deadline (s; default 0.3)");
  app.add_flag("--accept-any-writer", anyWriter,
               "do not require commanders to offer a deadline (e.g. a ROS 2 teleop with default "
               "QoS); the watchdog still applies");
  vsr::app::addWorldOptions(app, world);
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-drive", [&]() -> int {
    namespace tr = vsr::transport;
    const auto device = tr::DeviceProgram::start("vsr-drive", program);
    if (!device) return 0;  // --print-dds-config
    tr::DriveServerOptions options;
    vsr::devices::KinematicDriveOptions kinematic;
    if (auto s = tr::configSection(config, "drive")) tr::readDriveOptions(*s, options);
    if (auto s = tr::configSection(config, "kinematic")) {
      vsr::devices::readKinematicDriveOptions(*s, kinematic);
    }
    if (maxSpeed) options.maxSpeed = *maxSpeed;
    if (maxTurnRate) options.maxTurnRate = *maxTurnRate;
    if (timeout) options.commandTimeout = *timeout;
    if (anyWriter) options.requireDeadline = false;
    options.validate();

    std::unique_ptr<vsr::robot::DriveBase> base;
    if (backend == "world") {
      base = device->worldDrive(world);
    } else {
      base = std::make_unique<vsr::devices::KinematicDriveBase>(kinematic);
    }
    device->serve(*base, options, backend);
    return 0;
  });
}
