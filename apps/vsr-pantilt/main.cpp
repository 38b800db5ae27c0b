// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-pantilt: the pan-tilt head as a DDS device.
//
//   vsr-pantilt [--backend kinematic|world] [--config pantilt.yaml] [--rate-timeout S]
//               [--world-namespace sim] [--domain N] [--namespace NS]
//
// Subscribes to sensor_msgs/JointState commands on head/command (angles in `position` or rates
// in `velocity`, joints "pan" and "tilt"), enforces the joint and rate limits (commands beyond
// them are rejected, never applied), holds position when rate commands stop, and publishes
// sensor_msgs/JointState on head/joint_states and vsrover_msgs/HeadStatus (latched) on
// head/status. Run-time parameters on vsrover/pantilt/parameters.
//
// Backends: `kinematic` (default): an ideal head moving at its rate limit (limits in the
// config's `kinematic` section); `world`: the head of vsr-world's simulated rover. A real head
// is an adapter implementing vsr::robot::PanTilt.
#include <spdlog/spdlog.h>

#include <memory>
#include <optional>

#include "vsrover/transport/head.h"
#include "vsrover/transport/kinematic.h"
#include "vsrover/transport/parameters.h"
#include "vsrover_app/cli.h"
#include "vsrover_dds_app/device_app.h"

namespace {

struct KinematicHead {
  vsr::robot::HeadLimits limits;
  double pan0 = 0.0;
  double tilt0 = 0.0;
};

void readKinematic(const vsr::config::Node& n, KinematicHead& k) {
  n.allowOnly({"pan_min", "pan_max", "tilt_min", "tilt_max", "max_rate", "pan0", "tilt0"});
  n.read("pan_min", k.limits.panMin);
  n.read("pan_max", k.limits.panMax);
  n.read("tilt_min", k.limits.tiltMin);
  n.read("tilt_max", k.limits.tiltMax);
  n.read("max_rate", k.limits.maxRate);
  n.read("pan0", k.pan0);
  n.read("tilt0", k.tilt0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The pan-tilt head as a DDS device: JointState commands on head/command with "
               "joint and rate limits, JointState on head/joint_states, HeadStatus on head/status."};
  vsr::ddsapp::CommonOptions common;
  vsr::ddsapp::addCommonOptions(app, common);
  std::string backend = "kinematic";
  std::string config;
  std::string worldNs = "sim";
  std::optional<double> rateTimeout;
  app.add_option("--backend", backend, "kinematic (default) or world (vsr-world's head)")
      ->check(CLI::IsMember({"kinematic", "world"}));
  app.add_option("--config", config, "YAML with sections 'pantilt' (limits, timeouts) and 'kinematic'");
  app.add_option("--rate-timeout", rateTimeout, "rate commands older than this stop the head (s; default 0.3)");
  app.add_option("--world-namespace", worldNs, "namespace of vsr-world's devices (default sim)");
  CLI11_PARSE(app, argc, argv);

  return vsr::app::runMain("vsr-pantilt", [&]() -> int {
    namespace tr = vsr::transport;
    tr::DomainOptions domain;
    if (!vsr::ddsapp::start("vsr-pantilt", common, domain)) return 0;
    tr::PanTiltServerOptions options;
    KinematicHead kinematic;
    if (auto s = vsr::ddsapp::configSection(config, "pantilt")) tr::readPanTiltOptions(*s, options);
    if (auto s = vsr::ddsapp::configSection(config, "kinematic")) readKinematic(*s, kinematic);
    if (rateTimeout) options.rateTimeout = *rateTimeout;
    options.validate();

    tr::Participant participant(domain);
    std::unique_ptr<vsr::robot::PanTilt> head;
    if (backend == "world") {
      auto world = std::make_unique<tr::DdsPanTilt>(participant, tr::DdsPanTiltOptions{worldNs, 0.3});
      if (!world->waitForServer(10.0)) {
        throw vsr::transport::DdsError("no world head on namespace '" + worldNs +
                                       "' within 10 s (is vsr-world running?)");
      }
      head = std::move(world);
    } else {
      head = std::make_unique<tr::KinematicPanTilt>(kinematic.limits, kinematic.pan0, kinematic.tilt0);
    }
    tr::PanTiltServer server(participant, *head, options, common.ns, vsr::ddsapp::logEvents());
    tr::ParameterServer params(
        participant, common.ns, "pantilt",
        [&](const vsr::config::Node& root) {
          tr::PanTiltServerOptions next = server.options();
          tr::readPanTiltRuntimeParameters(root, next);
          server.setOptions(next);
          return tr::toYaml(server.options());
        },
        tr::toYaml(server.options()), vsr::ddsapp::logEvents());
    tr::WaitSet waitset(participant);
    server.attach(waitset);
    waitset.attach(params.dataCondition());
    const vsr::robot::HeadLimits l = server.report().limits;
    spdlog::info("pan-tilt ready ({} backend): pan {} .. {} rad, tilt {} .. {} rad, {} rad/s",
                 backend, l.panMin, l.panMax, l.tiltMin, l.tiltMax, l.maxRate);
    vsr::ddsapp::runLoop(waitset, {[&] { return server.process(); },
                                   [&] { params.process(); return 1.0; }});
    server.hold("shutdown");
    return 0;
  });
}
