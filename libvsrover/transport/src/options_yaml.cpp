// SPDX-License-Identifier: GPL-2.0-or-later
// YAML bindings of the device servers' options (declared beside the options in drive.h, head.h
// and camera.h): the --config sections of vsr-drive and vsr-pantilt, the run-time parameter
// sets of the three device programs, and the parameter echoes they publish.
//
// These readers validate with the options' own validate(), so an out-of-range value is a
// vsr::InvalidArgument (the message the parameter answer carries), not a vsr::ConfigError.
#include <array>
#include <span>
#include <string>
#include <string_view>

#include "vsrover/config/fields.h"
#include "vsrover/transport/camera.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/head.h"

namespace vsr::transport {
namespace {

using config::field;
using config::Fields;

// The echoes keep six significant digits (printf's %g): what an operator reads back.
constexpr int kEchoDigits = 6;

// Keys that may not change while the program runs (they set QoS or identity at start-up).
constexpr std::array<std::string_view, 3> kDriveFixed{"command_timeout", "require_deadline",
                                                      "backend_period"};
constexpr std::array<std::string_view, 2> kPanTiltFixed{"rate_timeout", "backend_period"};
constexpr std::array<std::string_view, 2> kCameraFixed{"left_frame_id", "right_frame_id"};

// Keys of \p fixed in map \p n are refused with \p why.
void refuseFixed(const config::Node& n, std::span<const std::string_view> fixed,
                 const std::string& why) {
  for (std::string_view key : fixed) {
    if (n.has(key)) n.child(key).fail(why);
  }
}

const Fields<DriveServerOptions>& driveFields() {
  using O = DriveServerOptions;
  static const Fields<O> table(
      {
          field("max_speed", &O::maxSpeed),
          field("max_turn_rate", &O::maxTurnRate),
          field("command_timeout", &O::commandTimeout),
          field("require_deadline", &O::requireDeadline),
          field("max_command_age", &O::maxCommandAge),
          field("state_period", &O::statePeriod),
          field("backend_period", &O::backendPeriod),
          field("stop_on_rejected", &O::stopOnRejected),
      },
      nullptr);
  return table;
}

const Fields<PanTiltServerOptions>& panTiltFields() {
  using O = PanTiltServerOptions;
  static const Fields<O> table(
      {
          field("rate_timeout", &O::rateTimeout),
          field("max_command_age", &O::maxCommandAge),
          field("state_period", &O::statePeriod),
          field("status_period", &O::statusPeriod),
          field("backend_period", &O::backendPeriod),
          field("pan_min", &O::panMin),
          field("pan_max", &O::panMax),
          field("tilt_min", &O::tiltMin),
          field("tilt_max", &O::tiltMax),
          field("max_rate", &O::maxRate),
      },
      nullptr);
  return table;
}

// Only the fault drills change at run time; the frame ids are fixed.
const Fields<CameraServerOptions>& cameraRuntimeFields() {
  using O = CameraServerOptions;
  static const Fields<O> table(
      {
          field("drop_every", &O::dropEvery),
          field("delay", &O::delay),
          field("max_queue", &O::maxQueue),
      },
      nullptr);
  return table;
}

}  // namespace

void readDriveOptions(const config::Node& n, DriveServerOptions& o) {
  driveFields().read(n, o);
  o.validate();
}

void readDriveRuntimeParameters(const config::Node& n, DriveServerOptions& o) {
  static const Fields<DriveServerOptions> runtime = driveFields().without(kDriveFixed);
  refuseFixed(n, kDriveFixed,
              "cannot change while vsr-drive runs (it sets the command reader's QoS)");
  runtime.read(n, o);
  o.validate();
}

std::string toYaml(const DriveServerOptions& o) {
  return config::document(o, driveFields(), kEchoDigits);
}

void readPanTiltOptions(const config::Node& n, PanTiltServerOptions& o) {
  panTiltFields().read(n, o);
  o.validate();
}

void readPanTiltRuntimeParameters(const config::Node& n, PanTiltServerOptions& o) {
  static const Fields<PanTiltServerOptions> runtime = panTiltFields().without(kPanTiltFixed);
  refuseFixed(n, kPanTiltFixed, "cannot change while vsr-pantilt runs");
  runtime.read(n, o);
  o.validate();
}

std::string toYaml(const PanTiltServerOptions& o) {
  return config::document(o, panTiltFields(), kEchoDigits);
}

void readCameraRuntimeParameters(const config::Node& n, CameraServerOptions& o) {
  refuseFixed(n, kCameraFixed, "cannot change while vsr-camera runs");
  cameraRuntimeFields().read(n, o);
  o.validate();
}

std::string toYaml(const CameraServerOptions& o) {
  return config::document(o, cameraRuntimeFields(), kEchoDigits);
}

}  // namespace vsr::transport
