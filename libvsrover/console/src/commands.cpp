// SPDX-License-Identifier: GPL-2.0-or-later
// The console's commands: what each puts on the uplink, what the console refuses itself (the
// rover validates the rest), and what each notice waits for. What the operator sent is read
// before the console's lock is taken; the lock is held only to apply it.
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

// What a DDS time stamp carries (builtin_interfaces/Time: an int32 count of seconds).
constexpr double kMaxStamp = 2147483647.0;
// Pixels, before a frame came down to measure them against.
constexpr double kMaxPixel = 65535.0;
// A stamp read back from the page's text of a frame's stamp (9 decimals) may exceed it by this.
constexpr double kStampSlack = 1e-6;

std::string refusal(const std::string& why) {
  return "refused by the console: " + why;
}

// Why the console refuses the pixel (u, v) of the frame stamped \p stamp, given the latest
// frame that came down (none when \p frames is 0); empty when it does not.
std::string designationProblem(double u, double v, double stamp, const DownImage& latest,
                               std::uint64_t frames) {
  const bool sized = frames > 0 && latest.width > 0 && latest.height > 0;
  const auto pixel = [&](const char* name, const char* what, double x, int size) -> std::string {
    if (!std::isfinite(x)) return std::string(name) + " (" + what + ") is not a finite number";
    const double hi = sized ? size : kMaxPixel;
    if (x < 0.0 || x > hi) {
      return std::string(name) + " = " + formatNumber(x) + " is outside " +
             (sized ? "the latest frame" : "the pixels a frame may have") + " (0 .. " +
             formatNumber(hi) + ")";
    }
    return {};
  };
  if (std::string why = pixel("u", "the pixel's column", u, latest.width); !why.empty()) return why;
  if (std::string why = pixel("v", "the pixel's row", v, latest.height); !why.empty()) return why;
  if (!std::isfinite(stamp)) {
    return "stamp (the capture time of the frame designated in) is not a finite number";
  }
  if (stamp < 0.0 || stamp > kMaxStamp) {
    return "stamp = " + formatNumber(stamp, 10) +
           " s is outside 0 .. 2147483647 s (what a DDS time stamp carries)";
  }
  if (frames > 0 && stamp > latest.stamp + kStampSlack) {
    return "stamp = " + formatNumber(stamp, 10) +
           " s is after the latest frame that came down (t = " + formatNumber(latest.stamp, 10) +
           " s)";
  }
  return {};
}

// Why the console refuses a servo parameter set; empty when it does not. Parses \p yaml: called
// before the console's lock is taken.
std::string parameterSetProblem(const std::string& yaml) {
  try {
    const YAML::Node n = YAML::Load(yaml);
    if (!n.IsMap()) return "the parameter set must be a YAML mapping";
  } catch (const YAML::Exception& e) {
    // Where and what, not what(): the page gets no library names.
    const std::string where = e.mark.is_null()
                                  ? std::string()
                                  : " at line " + std::to_string(e.mark.line + 1) + ", column " +
                                        std::to_string(e.mark.column + 1);
    return "the parameter set is not YAML" + where + ": " + e.msg;
  }
  return {};
}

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
  if (m.emergency) return m.refused(NoticeBox::kCommand, kInEmergency);
  if (const std::string why = designationProblem(u, v, stamp, m.view.image(), m.view.imageSeq());
      !why.empty()) {
    return m.refused(NoticeBox::kCommand, refusal(why));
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
                 NoticeBox::kCommand, [&m, d](std::uint64_t notice) {
                   m.link.writeDesignation(d);
                   m.view.awaitDesignation(d.id, notice);
                 });
}

CommandReceipt Console::approach() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (m.emergency) return m.refused(NoticeBox::kCommand, kInEmergency);
  robot::Designation d;
  d.id = m.nextId++;
  d.action = robot::DesignationAction::kApproach;
  d.time = m.view.image().stamp;
  d.u = std::nan("");
  d.v = std::nan("");
  return m.queue("designation " + std::to_string(d.id) + ": drive to the target",
                 NoticeBox::kCommand, [&m, d](std::uint64_t notice) {
                   m.link.writeDesignation(d);
                   m.view.awaitDesignation(d.id, notice);
                 });
}

CommandReceipt Console::Impl::queueStop() {
  robot::Designation d;
  d.id = nextId++;
  d.action = robot::DesignationAction::kCancel;
  // Stamped with the rover's newest frame known here: a cancel must not be refused as stale.
  d.time = view.status() ? view.status()->time : view.image().stamp;
  return queue("designation " + std::to_string(d.id) + ": stop", NoticeBox::kCommand,
               [this, d](std::uint64_t notice) mutable {
                 if (view.status()) d.time = std::max(d.time, view.status()->time);
                 link.writeDesignation(d);
                 view.awaitDesignation(d.id, notice);
               });
}

CommandReceipt Console::stop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->queueStop();
}

CommandReceipt Console::emergencyStop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  m.emergency = true;
  (void)m.queueStop();
  return m.queue("EMERGENCY STOP: drive max_speed 0, max_turn_rate 0", NoticeBox::kCommand,
                 [&m](std::uint64_t notice) {
                   const std::uint32_t revision =
                       m.link.sendParameters("drive", "max_speed: 0\nmax_turn_rate: 0\n");
                   m.view.awaitParameterAnswer("drive", revision, notice, "emergency stop", false);
                 });
}

CommandReceipt Console::resetEmergencyStop() {
  Impl& m = *impl_;
  std::string startup;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    if (!m.emergency) return m.refused(NoticeBox::kCommand, "no emergency stop in force");
    startup = m.link.driveStartupYaml();
  }
  // vsr-drive's start-up parameters are read outside the lock.
  std::string restore;
  try {
    const YAML::Node n = YAML::Load(startup);
    restore = "max_speed: " + n["max_speed"].as<std::string>() +
              "\nmax_turn_rate: " + n["max_turn_rate"].as<std::string>() + "\n";
  } catch (const YAML::Exception&) {
    restore.clear();
  }
  std::lock_guard<std::mutex> lock(m.mutex);
  if (!m.emergency) return m.refused(NoticeBox::kCommand, "no emergency stop in force");
  if (restore.empty()) {
    return m.refused(NoticeBox::kCommand,
                     "cannot reset: vsr-drive's start-up parameters were not seen");
  }
  m.emergency = false;
  return m.queue("reset emergency stop: drive " + restore.substr(0, restore.size() - 1),
                 NoticeBox::kCommand, [&m, restore](std::uint64_t notice) {
                   const std::uint32_t revision = m.link.sendParameters("drive", restore);
                   m.view.awaitParameterAnswer("drive", revision, notice, "emergency stop reset",
                                               false);
                 });
}

CommandReceipt Console::lookAt(double panDeg, double tiltDeg) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (!std::isfinite(panDeg)) {
    return m.refused(NoticeBox::kCommand, refusal("pan_deg is not a finite number"));
  }
  if (!std::isfinite(tiltDeg)) {
    return m.refused(NoticeBox::kCommand, refusal("tilt_deg is not a finite number"));
  }
  const auto& status = m.view.status();
  if (status && (status->state == "arrived" || status->state == "aborted")) {
    // The servo still fixates (arrived) or holds (aborted) the head: release it first.
    const std::uint32_t id = m.nextId++;
    m.queue("sequence " + std::to_string(id) + ": release the head", std::nullopt,
            [&m, id](std::uint64_t) {
              m.link.sendParameters(transport::kSequenceNode,
                                    "id: " + std::to_string(id) + "\nrelease: true\n");
            });
  }
  const double pan = radians(panDeg), tilt = radians(tiltDeg);
  const std::string label =
      "head to pan " + formatNumber(panDeg) + " deg, tilt " + formatNumber(tiltDeg) + " deg";
  return m.queue(label, NoticeBox::kCommand, [&m, pan, tilt, label](std::uint64_t notice) {
    // The pan-tilt's counters before it gets this command: what it does with it shows in the
    // next ones that come down.
    const transport::HeadStatusReport before =
        m.link.headStatus().value_or(transport::HeadStatusReport{});
    m.link.commandHead(pan, tilt);
    m.view.awaitHeadAnswer(notice, label, pan, tilt, before);
  });
}

CommandReceipt Console::setServoParameters(const std::string& yaml) {
  // Parsed before the lock is taken: a large set must not stall the DDS side and the page.
  const std::string why = parameterSetProblem(yaml);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (!why.empty()) return m.refused(NoticeBox::kParameters, refusal(why));
  return m.queue("servo parameters", NoticeBox::kParameters, [&m, yaml](std::uint64_t notice) {
    const std::uint32_t revision = m.link.sendParameters("servo", yaml);
    m.view.awaitParameterAnswer("servo", revision, notice, "", false);
  });
}

CommandReceipt Console::uploadSequence(double u, double v, double stamp, double stoppingDistance,
                                       const std::vector<double>& pansDeg, double tiltDeg) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  if (m.emergency) return m.refused(NoticeBox::kCommand, kInEmergency);
  std::string why = designationProblem(u, v, stamp, m.view.image(), m.view.imageSeq());
  if (why.empty() && pansDeg.empty())
    why = "pan_deg has no angles (a sequence's panorama needs one)";
  for (std::size_t i = 0; why.empty() && i < pansDeg.size(); ++i) {
    if (!std::isfinite(pansDeg[i]))
      why = "pan_deg[" + std::to_string(i) + "] is not a finite number";
  }
  if (why.empty() && !std::isfinite(tiltDeg)) why = "tilt_deg is not a finite number";
  if (!why.empty()) return m.refused(NoticeBox::kCommand, refusal(why));
  const std::uint32_t id = m.nextId++;
  const std::string yaml = sequenceYaml(id, u, v, stamp, stoppingDistance, pansDeg, tiltDeg);
  m.view.designationSent(id, u, v, stamp, "sequence");
  return m.queue("sequence " + std::to_string(id) + ": approach (" + formatFixed(u, 1) + ", " +
                     formatFixed(v, 1) + "), panorama of " + std::to_string(pansDeg.size()) +
                     " images, report",
                 NoticeBox::kCommand, [&m, yaml, id](std::uint64_t notice) {
                   const std::uint32_t revision =
                       m.link.sendParameters(transport::kSequenceNode, yaml);
                   // Refused by the sequence node (malformed), or answered by the servo.
                   m.view.awaitParameterAnswer(std::string(transport::kSequenceNode), revision,
                                               notice, "sequence " + std::to_string(id), true);
                   m.view.awaitDesignation(id, notice);
                 });
}

}  // namespace vsr::console
