// SPDX-License-Identifier: GPL-2.0-or-later
// The console's commands: what each puts on the uplink, and what the console refuses itself
// (the rover validates the rest).
#include <algorithm>
#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "console_impl.h"

#include "vsrover/core/format.h"
#include "vsrover/core/units.h"
#include "vsrover/transport/sequence_channel.h"

namespace vsr::console {
namespace {

constexpr const char* kInEmergency =
    "refused by the console: emergency stop in force (reset it first)";

}  // namespace

std::string sequenceYaml(std::uint32_t id, double u, double v, double stamp,
                         double stoppingDistance, const std::vector<double>& pansDeg,
                         double tiltDeg) {
  std::ostringstream y;
  y.precision(10);
  y << "id: " << id << "\nsteps:\n  - approach: {u: " << u << ", v: " << v << ", time: " << stamp
    << ", stopping_distance: " << (std::isfinite(stoppingDistance) ? stoppingDistance : 0.0)
    << "}\n  - panorama: {pan_deg: [";
  for (std::size_t i = 0; i < pansDeg.size(); ++i) y << (i ? ", " : "") << pansDeg[i];
  y << "], tilt_deg: " << tiltDeg << "}\n  - report: {}\n";
  return y.str();
}

CommandReceipt Console::designate(double u, double v, double stamp, bool approach,
                                  double stoppingDistance) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (m.emergency) return Impl::refused(kInEmergency);
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(stamp)) {
    return Impl::refused("refused by the console: the pixel and the image stamp must be numbers");
  }
  robot::Designation d;
  d.id = m.nextId++;
  d.action = approach ? robot::DesignationAction::kApproach : robot::DesignationAction::kFixate;
  d.time = stamp;
  d.u = u;
  d.v = v;
  d.stoppingDistance = std::isfinite(stoppingDistance) ? stoppingDistance : 0.0;
  m.view.designationSent(d.id, u, v, stamp, approach ? "approach" : "fixate");
  return m.queue("designation " + std::to_string(d.id) + " (" + formatFixed(u, 1) + ", " +
                     formatFixed(v, 1) + ") " + (approach ? "approach" : "fixate"),
                 [&m, d] { m.link.writeDesignation(d); });
}

CommandReceipt Console::approach() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (m.emergency) return Impl::refused(kInEmergency);
  robot::Designation d;
  d.id = m.nextId++;
  d.action = robot::DesignationAction::kApproach;
  d.time = m.view.image().stamp;
  d.u = std::nan("");
  d.v = std::nan("");
  return m.queue("designation " + std::to_string(d.id) + ": drive to the target",
                 [&m, d] { m.link.writeDesignation(d); });
}

CommandReceipt Console::stop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  robot::Designation d;
  d.id = m.nextId++;
  d.action = robot::DesignationAction::kCancel;
  // Stamped with the rover's newest frame known here: a cancel must not be refused as stale.
  d.time = m.view.status() ? m.view.status()->time : m.view.image().stamp;
  return m.queue("designation " + std::to_string(d.id) + ": stop", [&m, d]() mutable {
    if (m.view.status()) d.time = std::max(d.time, m.view.status()->time);
    m.link.writeDesignation(d);
  });
}

CommandReceipt Console::emergencyStop() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->emergency = true;
  }
  (void)stop();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  return m.queue("EMERGENCY STOP: drive max_speed 0, max_turn_rate 0",
                 [&m] { m.link.sendParameters("drive", "max_speed: 0\nmax_turn_rate: 0\n"); });
}

CommandReceipt Console::resetEmergencyStop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (!m.emergency) return Impl::refused("no emergency stop in force");
  std::string restore;
  try {
    const YAML::Node n = YAML::Load(m.link.driveStartupYaml());
    restore = "max_speed: " + n["max_speed"].as<std::string>() +
              "\nmax_turn_rate: " + n["max_turn_rate"].as<std::string>() + "\n";
  } catch (const YAML::Exception&) {
    return Impl::refused("cannot reset: vsr-drive's start-up parameters were not seen");
  }
  m.emergency = false;
  return m.queue("reset emergency stop: drive " + restore.substr(0, restore.size() - 1),
                 [&m, restore] { m.link.sendParameters("drive", restore); });
}

CommandReceipt Console::lookAt(double panDeg, double tiltDeg) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (!std::isfinite(panDeg) || !std::isfinite(tiltDeg)) {
    return Impl::refused("refused by the console: pan and tilt must be numbers");
  }
  const auto& status = m.view.status();
  if (status && (status->state == "arrived" || status->state == "aborted")) {
    // The servo still fixates (arrived) or holds (aborted) the head: release it first.
    const std::uint32_t id = m.nextId++;
    m.queue("sequence " + std::to_string(id) + ": release the head", [&m, id] {
      m.link.sendParameters(transport::kSequenceNode,
                            "id: " + std::to_string(id) + "\nrelease: true\n");
    });
  }
  const double pan = radians(panDeg), tilt = radians(tiltDeg);
  return m.queue(
      "head to pan " + formatFixed(panDeg, 1) + " deg, tilt " + formatFixed(tiltDeg, 1) + " deg",
      [&m, pan, tilt] { m.link.commandHead(pan, tilt); });
}

CommandReceipt Console::setServoParameters(const std::string& yaml) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  try {
    const YAML::Node n = YAML::Load(yaml);
    if (!n.IsMap()) {
      return Impl::refused("refused by the console: the parameter set must be a YAML mapping");
    }
  } catch (const YAML::Exception& e) {
    return Impl::refused(std::string("refused by the console: not YAML: ") + e.what());
  }
  return m.queue("servo parameters", [&m, yaml] { m.link.sendParameters("servo", yaml); });
}

CommandReceipt Console::uploadSequence(double u, double v, double stamp, double stoppingDistance,
                                       const std::vector<double>& pansDeg, double tiltDeg) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (m.emergency) return Impl::refused(kInEmergency);
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(stamp) || pansDeg.empty() ||
      !std::isfinite(tiltDeg)) {
    return Impl::refused(
        "refused by the console: a sequence needs a pixel, the image stamp, pan angles "
        "and a tilt");
  }
  const std::uint32_t id = m.nextId++;
  const std::string yaml = sequenceYaml(id, u, v, stamp, stoppingDistance, pansDeg, tiltDeg);
  m.view.designationSent(id, u, v, stamp, "sequence");
  return m.queue("sequence " + std::to_string(id) + ": approach (" + formatFixed(u, 1) + ", " +
                     formatFixed(v, 1) + "), panorama of " + std::to_string(pansDeg.size()) +
                     " images, report",
                 [&m, yaml] { m.link.sendParameters(transport::kSequenceNode, yaml); });
}

}  // namespace vsr::console
