// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The operator console's link to the rover over DDS: what the page sees (the left image,
/// the servo's status and its history, the head, the trajectory, parameter answers, the
/// on-board sequences' panoramas and reports, a log) and what it sends (designations, approach,
/// stop, emergency stop, head angles, parameter sets, command sequences), both through the
/// link delay (link.h).
///
/// Topics (docs/topics.md, docs/operator.md), namespace NS:
///  - in: rt/NS/camera/left/image_raw, rt/NS/vsrover/servo/status, rt/NS/head/joint_states,
///    rt/NS/clock, rt/NS/vsrover/{servo,drive,sequence}/parameter_status,
///    rt/NS/vsrover/sequence/report, rt/NS/vsrover/sequence/panorama, rt/NS/sim/truth (the
///    simulator's ground truth: the top-down trajectory; absent on a real rover);
///  - out: rt/NS/vsrover/designation, rt/NS/head/command,
///  rt/NS/vsrover/{servo,drive,sequence}/parameters.
///
/// The emergency stop cancels the designation (the servo stops the base and holds the head
/// every cycle) and sets vsr-drive's max_speed and max_turn_rate to 0, so that the drive
/// refuses every motion command, whoever sends it, until the operator resets it. It travels on
/// the uplink like every command: with a delay, it reaches the rover after the delay.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "link.h"

#include "vsrover/transport/participant.h"

namespace vsr::operatorapp {

struct ConsoleOptions {
  std::string ns;       ///< Namespace of the rover's topics (vsr-launch --namespace).
  std::string worldNs;  ///< Namespace of the simulator's truth (default: ns + "/sim").
  LinkOptions link;
  /// Camera frames sent down per simulated second (0.1 .. 30). Default 5: enough to watch,
  /// and a 6-minute downlink holds 1800 JPEG frames.
  double imageRate = 5.0;
  int jpegQuality = 85;  ///< 10 .. 100.
  /// Points kept in the time series and trajectory (100 .. 100000). Default 20000.
  int historyLimit = 20000;
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// What a command from the page became: queued on the uplink, or refused by the console.
struct CommandReceipt {
  bool queued = false;
  std::string message;
  double due = 0.0;  ///< When it reaches the rover (rover time).
  [[nodiscard]] nlohmann::json toJson() const;
};

/// The console's model. poll() runs in one thread (the DDS side); everything else may be
/// called from the HTTP threads at the same time.
class Console {
 public:
  /// \throws vsr::InvalidArgument (options), transport::DdsError.
  Console(const transport::Participant& participant, const ConsoleOptions& options);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  /// Takes what arrived, moves it into the downlink, releases what is due on both links.
  void poll();

  /// The page's view: GET /api/state. \p since: history points after this time only.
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
  CommandReceipt designate(double u, double v, double stamp, bool approach,
                           double stoppingDistance);
  /// Drive to the designated feature.
  CommandReceipt approach();
  /// Stop: cancel the designation (base stopped, head holding).
  CommandReceipt stop();
  /// Emergency stop (see the file comment); reset undoes the drive's limits.
  CommandReceipt emergencyStop();
  CommandReceipt resetEmergencyStop();
  /// Point the head (degrees); a finished designation is released first (the servo leaves the
  /// head alone when idle).
  CommandReceipt lookAt(double panDeg, double tiltDeg);
  /// A servo parameter set (YAML onto vsr-servo's options); the rover validates and echoes it.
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

}  // namespace vsr::operatorapp
