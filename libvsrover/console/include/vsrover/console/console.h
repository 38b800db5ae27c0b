// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The operator console's model, without its web page: the link to the rover over DDS and its
/// delays (link.h), the console's view of the rover (rover_view.h: the left image, the servo's
/// status and its history, the head, the trajectory, parameter answers, the on-board
/// sequences' panoramas and reports, a log), and the commands it sends (designations,
/// approach, stop, emergency stop, head angles, parameter sets, command sequences), each on
/// the uplink. vsr-operator serves it over HTTP (docs/operator.md).
///
/// The emergency stop cancels the designation (the servo stops the base and holds the head
/// every cycle) and sets vsr-drive's max_speed and max_turn_rate to 0, so that the drive
/// refuses every motion command, whoever sends it, until the operator resets it. It travels on
/// the uplink like every command: with a delay, it reaches the rover after the delay.
///
/// \code
///   Console console(participant, options);
///   ... one thread: for (;;) { console.poll(); sleep 5 ms; }
///   ... others: console.state(since), console.designate(u, v, stamp, false, 0.0), ...
/// \endcode
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsrover/console/link.h"
#include "vsrover/console/notices.h"
#include "vsrover/transport/participant.h"

namespace vsr::console {

/// What the console reads, how it sends it down, and how much it keeps.
struct ConsoleOptions {
  std::string ns;       ///< Namespace of the rover's topics (vsr-launch --namespace).
  std::string worldNs;  ///< Namespace of the simulator's truth (default: ns + "/sim").
  LinkOptions link;     ///< The link's delays.
  /// Camera frames sent down per simulated second (0.1 .. 30). Default 5: enough to watch,
  /// and a 6-minute downlink holds 1800 JPEG frames.
  double imageRate = 5.0;
  int jpegQuality = 85;  ///< JPEG quality of the frames sent down (10 .. 100). Default 85.
  /// Points kept in the time series and trajectory (100 .. 100000). Default 20000.
  int historyLimit = 20000;
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// What a command from the page became: queued on the uplink, or refused by the console.
struct CommandReceipt {
  bool queued = false;  ///< On the uplink; false: refused (message says why).
  std::string message;  ///< What the console logged.
  double due = 0.0;     ///< When it reaches the rover (rover time).
  /// Its notice as posted (notices.h): pending when queued, refused when not. Later changes
  /// (reached the rover, the rover's answer) are in state()'s notices.
  Notice notice;
  /// {"queued", "message", "due", "notice"} (due null when not finite; notice: Notice::toJson).
  [[nodiscard]] nlohmann::json toJson() const;
};

/// The console's model. poll() runs in one thread (the DDS side); everything else may be
/// called from the HTTP threads at the same time. Every call holds the console's lock only to
/// read or apply, never to parse what the operator sent (a parameter set is parsed before the
/// lock is taken), so a large request never stalls the images, the telemetry or the uplink.
///
/// The console refuses itself what it can judge (naming the field): non-finite pixels, angles
/// and stamps; a pixel outside the latest frame that came down; a stamp outside 0 ..
/// 2147483647 s (what a DDS time stamp carries) or after the latest frame that came down; a
/// parameter set that is not a YAML mapping; designations and sequences while the emergency
/// stop is in force. The rover validates the rest.
class Console {
 public:
  /// \throws vsr::InvalidArgument (options), transport::DdsError.
  Console(const transport::Participant& participant, const ConsoleOptions& options);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  /// Takes what arrived, moves it into the downlink, releases what is due on both links.
  void poll();

  /// The page's view: GET /api/state (RoverView::toJson, the time, the link and its uplink,
  /// the emergency stop). \p since: history points after this time only.
  [[nodiscard]] nlohmann::json state(double since) const;
  /// The latest left image that came down (JPEG), its sequence number and capture time; empty
  /// before one.
  [[nodiscard]] std::string imageJpeg(std::uint64_t* seq = nullptr, double* stamp = nullptr) const;
  /// A crop of that image around the tracked pixel, template-sized (JPEG; empty when nothing
  /// is tracked).
  [[nodiscard]] std::string templateJpeg() const;
  /// Panorama image \p index (JPEG; empty when there is none).
  [[nodiscard]] std::string panoramaJpeg(std::size_t index) const;

  /// Designate the pixel (u, v) of the image stamped \p stamp: fixate, or approach at once.
  /// Its notice learns the servo's answer.
  CommandReceipt designate(double u, double v, double stamp, bool approach,
                           double stoppingDistance);
  /// Drive to the designated feature.
  CommandReceipt approach();
  /// Stop: cancel the designation (base stopped, head holding).
  CommandReceipt stop();
  /// Emergency stop (see the file comment).
  CommandReceipt emergencyStop();
  /// Undoes the emergency stop: restores vsr-drive's start-up speed and turn-rate limits.
  CommandReceipt resetEmergencyStop();
  /// Point the head (degrees); a finished designation is released first (the servo leaves the
  /// head alone when idle). Its notice learns the pan-tilt's answer (accepted, or refused with
  /// the pan-tilt's reason, e.g. an angle outside its limits).
  CommandReceipt lookAt(double panDeg, double tiltDeg);
  /// A servo parameter set (YAML onto vsr-servo's options); the rover validates and echoes it,
  /// and its notice (parameters box) learns the answer. Parsed before the lock is taken.
  CommandReceipt setServoParameters(const std::string& yaml);
  /// Upload a command sequence (docs/operator.md): approach the pixel, then a panorama of
  /// \p pansDeg at \p tiltDeg, then a report. All in one uplink.
  CommandReceipt uploadSequence(double u, double v, double stamp, double stoppingDistance,
                                const std::vector<double>& pansDeg, double tiltDeg);

  /// Rover time (simulated when there is a clock).
  [[nodiscard]] double now() const;
  /// Latest downlinked simulator truth as JSON (null before one): for tests and reports.
  [[nodiscard]] nlohmann::json truth() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The parameter set of node `sequence` that uploads sequence \p id: approach the pixel
/// (\p u, \p v) of the image stamped \p stamp (stopping distance \p stoppingDistance, 0 when
/// not finite), a panorama of \p pansDeg at \p tiltDeg, a report (docs/operator.md).
[[nodiscard]] std::string sequenceYaml(std::uint32_t id, double u, double v, double stamp,
                                       double stoppingDistance, const std::vector<double>& pansDeg,
                                       double tiltDeg);

}  // namespace vsr::console
