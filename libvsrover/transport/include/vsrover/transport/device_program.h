// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The skeleton of vsrover's DDS programs, without a command line (the programs' CLI11 options
/// live in apps/common). Every DDS program shares the start (startProgram: logging on stderr
/// through spdlog, the namespace and domain checked, SIGINT/SIGTERM caught), event logging
/// (logEvents), configuration sections (configSection) and the single-threaded wait-set loop
/// (runLoop). A device program (vsr-drive, vsr-pantilt, vsr-camera) goes further: DeviceProgram
/// builds the participant, connects the `world` backend (the simulated rover's device in
/// vsr-world) or takes any other robot/ backend, and serves it until a stop signal.
///
/// \code
///   // after the command line filled `program`, `world`, `options`, `backend`:
///   const auto device = vsr::transport::DeviceProgram::start("vsr-drive", program);
///   if (!device) return 0;  // --print-dds-config
///   std::unique_ptr<vsr::robot::DriveBase> base =
///       backend == "world" ? device->worldDrive(world)
///                          : std::make_unique<vsr::devices::KinematicDriveBase>(kinematic);
///   device->serve(*base, options, backend);  // returns at SIGINT/SIGTERM, base stopped
/// \endcode
///
/// A device program that cannot reach its world refuses to serve: worldDrive(), worldHead()
/// and worldCamera() wait `WorldBackendOptions::timeout` for vsr-world's server and throw
/// WorldMissing when it is not there, before any command reader exists (docs/topics.md).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsrover/config/yaml.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/transport/camera.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/waitset.h"

namespace vsr::transport {

/// What every vsrover DDS program takes (apps/common adds them to a command line as --domain,
/// --namespace, --log-level, --print-dds-config).
struct ProgramOptions {
  int domain = -1;  ///< DDS domain id 0 .. 232; -1: ROS_DOMAIN_ID, else 0. Default -1.
  std::string ns;   ///< Namespace of the program's topics. Default none.
  std::string logLevel = "info";  ///< trace, debug, info, warn, error or off. Default info.
  bool printConfig = false;       ///< Print the loopback configuration and do nothing else.
};

/// Starts a DDS program named \p program: logging on stderr ("[time] [program] [level]
/// message") at options.logLevel, the namespace and domain checked, SIGINT and SIGTERM caught
/// (stopRequested()), \p domain filled, one line naming the domain and configuration logged.
/// With options.printConfig it prints the loopback configuration on stdout instead and returns
/// false. \throws vsr::InvalidArgument naming a bad log level, namespace or domain.
bool startProgram(const std::string& program, const ProgramOptions& options, DomainOptions& domain);

/// Logs server events through spdlog (warnings as warnings, the rest as info).
[[nodiscard]] EventHandler logEvents();

/// The sections of the device processes' configuration file (one file may serve them all).
inline constexpr std::array<std::string_view, 3> kDeviceConfigSections = {"drive", "pantilt",
                                                                          "kinematic"};

/// Section \p name of the YAML file \p file; std::nullopt when \p file is empty (no --config)
/// (or an empty file) or has no such section. \throws vsr::IoError, vsr::ConfigError naming the
/// file when it is not YAML, not a map of sections, or has a key that is not one of
/// kDeviceConfigSections (a misspelt "driv" is refused, not ignored).
[[nodiscard]] std::optional<config::Node> configSection(const std::string& file, const char* name);

/// Runs until SIGINT or SIGTERM: each pass calls every processor (each returns the seconds until
/// it needs to run again) and waits on \p waitset for at most the smallest of them (and at most
/// 50 ms, to notice the signal). \p stop, if set, is checked too. Logs the signal that ended it.
void runLoop(WaitSet& waitset, const std::vector<std::function<double()>>& processors,
             const std::function<bool()>& stop = {});

/// Where a device program finds vsr-world's device (`--backend world`).
struct WorldBackendOptions {
  std::string ns = "sim";  ///< Namespace of vsr-world's devices. Default "sim".
  /// How long to wait for vsr-world's server at the start (s, 0.1 .. 3600); without it the
  /// program exits. Default 10.
  double timeout = 10.0;
  /// \throws vsr::InvalidArgument naming the field and its range, or a bad namespace.
  void validate() const;
};

/// vsr-world's server of the device was not there within WorldBackendOptions::timeout.
class WorldMissing : public DdsError {
 public:
  using DdsError::DdsError;
};

/// A running device program: started (startProgram), with its participant.
class DeviceProgram {
 public:
  /// Starts \p program (startProgram) and creates the participant. Returns nullptr when
  /// options.printConfig (the configuration was printed).
  /// \throws vsr::InvalidArgument (options), DdsError (participant).
  static std::unique_ptr<DeviceProgram> start(const std::string& program,
                                              const ProgramOptions& options);

  [[nodiscard]] const Participant& participant() const { return participant_; }
  /// The namespace the program serves its device in.
  [[nodiscard]] const std::string& ns() const { return ns_; }

  /// vsr-world's drive, head or cameras as this program's backend, once its server answered.
  /// \throws WorldMissing "no world drive on namespace 'sim' within 10 s (is vsr-world
  /// running?)", vsr::InvalidArgument for bad \p world options.
  [[nodiscard]] std::unique_ptr<robot::DriveBase> worldDrive(
      const WorldBackendOptions& world) const;
  [[nodiscard]] std::unique_ptr<robot::PanTilt> worldHead(const WorldBackendOptions& world) const;
  [[nodiscard]] std::unique_ptr<robot::StereoCamera> worldCamera(
      const WorldBackendOptions& world) const;

  /// Serves \p backend as the drive (DriveServer, run-time parameters of node `drive`) until a
  /// stop signal, then stops the base. \p backendName names it in the start-up line.
  void serve(robot::DriveBase& backend, const DriveServerOptions& options,
             std::string_view backendName) const;
  /// Serves \p backend as the pan-tilt head (PanTiltServer, node `pantilt`) until a stop
  /// signal, then holds it.
  void serve(robot::PanTilt& backend, const PanTiltServerOptions& options,
             std::string_view backendName) const;
  /// Publishes the frames of \p camera (CameraServer, node `camera`) until a stop signal, or
  /// until \p finished (if set) says the camera has no more frames and the queue is drained.
  void serve(robot::StereoCamera& camera, const CameraServerOptions& options,
             std::string_view backendName, const std::function<bool()>& finished = {}) const;

 private:
  DeviceProgram(const DomainOptions& domain, std::string ns);
  Participant participant_;
  std::string ns_;
};

}  // namespace vsr::transport
