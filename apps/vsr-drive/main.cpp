// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-drive: the skid-steer base as a DDS device.
//
//   vsr-drive [--backend kinematic|world] [--config drive.yaml] [--max-speed V]
//             [--max-turn-rate W] [--command-timeout S] [--accept-any-writer]
//             [--world-namespace sim] [--domain N] [--namespace NS]
//
// Subscribes to geometry_msgs/Twist on cmd_vel, enforces the limits (out-of-range commands are
// rejected, never applied) and the watchdog (the base stops within the command timeout when
// commands stop or the commander disappears, and moves again only on fresh commands), and
// publishes vsrover_msgs/DriveState on drive/state. Run-time parameters arrive on
// vsrover/drive/parameters (docs/topics.md).
//
// Backends: `kinematic` (default) is an ideal base with limited acceleration, for running the
// drive on its own; `world` drives the simulated rover of vsr-world (through its DDS drive in
// the world's namespace). A real base is an adapter implementing vsr::robot::DriveBase, used
// instead of these two here.
#include <spdlog/spdlog.h>

#include <memory>
#include <optional>

#include "vsrover/transport/drive.h"
#include "vsrover/transport/kinematic.h"
#include "vsrover/transport/parameters.h"
#include "vsrover_app/cli.h"
#include "vsrover_dds_app/device_app.h"

namespace {

void readKinematic(const vsr::config::Node& n, vsr::transport::KinematicDriveOptions& o) {
  n.allowOnly({"max_accel", "max_turn_accel"});
  n.read("max_accel", o.maxAccel);
  n.read("max_turn_accel", o.maxTurnAccel);
  o.validate();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The drive base as a DDS device: Twist commands on cmd_vel with limits and a "
               "watchdog, DriveState on drive/state."};
  vsr::ddsapp::CommonOptions common;
  vsr::ddsapp::addCommonOptions(app, common);
  std::string backend = "kinematic";
  std::string config;
  std::string worldNs = "sim";
  std::optional<double> maxSpeed, maxTurnRate, timeout;
  bool anyWriter = false;
  app.add_option("--backend", backend, "kinematic (default) or world (vsr-world's rover)")
      ->check(CLI::IsMember({"kinematic", "world"}));
  app.add_option("--config", config, "YAML with sections 'drive' (limits, watchdog) and 'kinematic'");
  app.add_option("--max-speed", maxSpeed, "|v| limit (m/s; default 0.09)");
  app.add_option("--max-turn-rate", maxTurnRate, "|w| limit (rad/s; default 0.25)");
  app.add_option("--command-timeout", timeout, "watchdog and required deadline (s; default 0.3)");
  app.add_flag("--accept-any-writer", anyWriter,
               "do not require commanders to offer a deadline (e.g. a ROS 2 teleop with default "
               "QoS); the watchdog still applies");
  app.add_option("--world-namespace", worldNs, "namespace of vsr-world's devices (default sim)");
  CLI11_PARSE(app, argc, argv);

  return vsr::app::runMain("vsr-drive", [&]() -> int {
    namespace tr = vsr::transport;
    tr::DomainOptions domain;
    if (!vsr::ddsapp::start("vsr-drive", common, domain)) return 0;
    tr::DriveServerOptions options;
    tr::KinematicDriveOptions kinematic;
    if (auto s = vsr::ddsapp::configSection(config, "drive")) tr::readDriveOptions(*s, options);
    if (auto s = vsr::ddsapp::configSection(config, "kinematic")) readKinematic(*s, kinematic);
    if (maxSpeed) options.maxSpeed = *maxSpeed;
    if (maxTurnRate) options.maxTurnRate = *maxTurnRate;
    if (timeout) options.commandTimeout = *timeout;
    if (anyWriter) options.requireDeadline = false;
    options.validate();

    tr::Participant participant(domain);
    std::unique_ptr<vsr::robot::DriveBase> base;
    if (backend == "world") {
      auto world = std::make_unique<tr::DdsDriveBase>(participant, tr::DdsDriveBaseOptions{worldNs, 0.3});
      if (!world->waitForServer(10.0)) {
        spdlog::warn("no world drive on namespace '{}' yet (is vsr-world running?)", worldNs);
      }
      base = std::move(world);
    } else {
      base = std::make_unique<tr::KinematicDriveBase>(kinematic);
    }
    tr::DriveServer server(participant, *base, options, common.ns, vsr::ddsapp::logEvents());
    tr::ParameterServer params(
        participant, common.ns, "drive",
        [&](const vsr::config::Node& root) {
          tr::DriveServerOptions next = server.options();
          tr::readDriveRuntimeParameters(root, next);
          server.setOptions(next);
          return tr::toYaml(server.options());
        },
        tr::toYaml(server.options()), vsr::ddsapp::logEvents());
    tr::WaitSet waitset(participant);
    server.attach(waitset);
    waitset.attach(params.dataCondition());
    spdlog::info("drive ready ({} backend): max_speed {} m/s, max_turn_rate {} rad/s, "
                 "command_timeout {} s{}", backend, options.maxSpeed, options.maxTurnRate,
                 options.commandTimeout, options.requireDeadline ? "" : ", any writer accepted");
    vsr::ddsapp::runLoop(waitset, {[&] { return server.process(); },
                                   [&] { params.process(); return 1.0; }});
    server.stop("shutdown");
    return 0;
  });
}
