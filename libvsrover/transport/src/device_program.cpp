// SPDX-License-Identifier: GPL-2.0-or-later
// The device programs' skeleton (device_program.h): the world backend and serving a device.
#include "vsrover/transport/device_program.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>

#include "check.h"

#include "vsrover/transport/parameters.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {
namespace {

// \p client once vsr-world's server of \p device answered, else WorldMissing.
template <class Client>
std::unique_ptr<Client> answered(std::unique_ptr<Client> client, const char* device,
                                 const WorldBackendOptions& world) {
  if (!client->waitForServer(world.timeout)) {
    throw WorldMissing(std::string("no world ") + device + " on namespace '" + world.ns +
                       "' within " + formatNumber(world.timeout) + " s (is vsr-world running?)");
  }
  return client;
}

// The run-time parameters of \p server as node \p node: a set is read over the options in force
// by \p read, handed to \p apply, and answered with the options then in force.
template <class Server, class Options>
ParameterServer parametersOf(const DeviceProgram& program, const char* node, const Server& server,
                             void (*read)(const config::Node&, Options&),
                             std::function<void(const Options&)> apply) {
  return ParameterServer(
      program.participant(), program.ns(), node,
      [&server, read, apply = std::move(apply)](const config::Node& root) {
        Options next = server.options();
        read(root, next);
        apply(next);
        return toYaml(server.options());
      },
      toYaml(server.options()), logEvents());
}

// Serves \p backend through a command-taking Server (drive, head) and its run-time parameters
// (node \p node: a set is read by \p read and applied by setOptions) on one wait set until a
// stop signal. \p ready logs the start-up line once both are attached; \p shutdown brings the
// device to rest.
template <class Server, class Backend, class Options>
void serveCommands(const DeviceProgram& program, Backend& backend, const Options& options,
                   const char* node, void (*read)(const config::Node&, Options&),
                   const std::function<void(const Server&)>& ready,
                   const std::function<void(Server&)>& shutdown) {
  Server server(program.participant(), backend, options, program.ns(), logEvents());
  ParameterServer params = parametersOf<Server, Options>(
      program, node, server, read, [&](const Options& next) { server.setOptions(next); });
  WaitSet waitset(program.participant());
  server.attach(waitset);
  waitset.attach(params.dataCondition());
  ready(server);
  runLoop(waitset, {[&] { return server.process(); },
                    [&] {
                      params.process();
                      return 1.0;
                    }});
  shutdown(server);
}

}  // namespace

void WorldBackendOptions::validate() const {
  validateNamespace(ns);
  detail::checkRange("world backend", "timeout", timeout, 0.1, 3600.0, " s");
}

DeviceProgram::DeviceProgram(const DomainOptions& domain, std::string ns)
    : participant_(domain), ns_(std::move(ns)) {}

std::unique_ptr<DeviceProgram> DeviceProgram::start(const std::string& program,
                                                    const ProgramOptions& options) {
  DomainOptions domain;
  if (!startProgram(program, options, domain)) return nullptr;
  return std::unique_ptr<DeviceProgram>(new DeviceProgram(domain, options.ns));
}

std::unique_ptr<robot::DriveBase> DeviceProgram::worldDrive(
    const WorldBackendOptions& world) const {
  world.validate();
  return answered(std::make_unique<DdsDriveBase>(participant_, DdsDriveBaseOptions{world.ns, 0.3}),
                  "drive", world);
}

std::unique_ptr<robot::PanTilt> DeviceProgram::worldHead(const WorldBackendOptions& world) const {
  world.validate();
  return answered(std::make_unique<DdsPanTilt>(participant_, DdsPanTiltOptions{world.ns, 0.3}),
                  "head", world);
}

std::unique_ptr<robot::StereoCamera> DeviceProgram::worldCamera(
    const WorldBackendOptions& world) const {
  world.validate();
  return answered(std::make_unique<DdsStereoCamera>(participant_, DdsStereoCameraOptions{world.ns}),
                  "camera", world);
}

void DeviceProgram::serve(robot::DriveBase& backend, const DriveServerOptions& options,
                          std::string_view backendName) const {
  serveCommands<DriveServer>(
      *this, backend, options, "drive", &readDriveRuntimeParameters,
      [&](const DriveServer&) {
        spdlog::info(
            "drive ready ({} backend): max_speed {} m/s, max_turn_rate {} rad/s, "
            "command_timeout {} s{}",
            backendName, options.maxSpeed, options.maxTurnRate, options.commandTimeout,
            options.requireDeadline ? "" : ", any writer accepted");
      },
      [](DriveServer& server) { server.stop("shutdown"); });
}

void DeviceProgram::serve(robot::PanTilt& backend, const PanTiltServerOptions& options,
                          std::string_view backendName) const {
  serveCommands<PanTiltServer>(
      *this, backend, options, "pantilt", &readPanTiltRuntimeParameters,
      [&](const PanTiltServer& server) {
        const robot::HeadLimits l = server.report().limits;
        spdlog::info("pan-tilt ready ({} backend): pan {} .. {} rad, tilt {} .. {} rad, {} rad/s",
                     backendName, l.panMin, l.panMax, l.tiltMin, l.tiltMax, l.maxRate);
      },
      [](PanTiltServer& server) { server.hold("shutdown"); });
}

void DeviceProgram::serve(robot::StereoCamera& camera, const CameraServerOptions& options,
                          std::string_view backendName,
                          const std::function<bool()>& finished) const {
  const robot::CameraModel model = camera.model();
  CameraServer server(participant_, model, options, ns_);
  spdlog::info(
      "camera ready ({} backend): {}x{}, px {:.1f}, baseline {} m{}{}", backendName, model.width,
      model.height, model.px, model.baseline,
      options.dropEvery > 0 ? ", dropping every " + std::to_string(options.dropEvery) + "th frame"
                            : "",
      options.delay > 0 ? ", delaying frames by " + std::to_string(options.delay) + " s" : "");
  ParameterServer params = parametersOf<CameraServer, CameraServerOptions>(
      *this, "camera", server, &readCameraRuntimeParameters, [&](const CameraServerOptions& next) {
        server.setDrills(next);
        spdlog::info("fault drills: drop_every {}, delay {} s", next.dropEvery, next.delay);
      });
  // Not a wait-set loop: grabbing a frame is the wait.
  robot::StereoFrame frame;
  std::uint64_t lastReport = 0;
  while (!stopRequested()) {
    params.process();
    const double wait = std::min(0.05, server.process());
    if (finished && finished()) {
      const double next = server.process();
      if (next >= 1.0) break;  // queue drained
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(next, 0.05)));
      continue;
    }
    if (camera.grab(frame, wait)) server.publish(frame);
    server.process();
    if (server.published() >= lastReport + 100) {
      lastReport = server.published();
      spdlog::info("{} frames published, {} dropped", server.published(), server.dropped());
    }
  }
  spdlog::info("{} frames published, {} dropped", server.published(), server.dropped());
}

}  // namespace vsr::transport
