// SPDX-License-Identifier: GPL-2.0-or-later
// The console's DDS side (private to the layer): the rover's topics the console reads and
// writes, and the rover's time. What it reads becomes downlink items (downlink.h) stamped with
// the time they arrived; what it writes is called when a command leaves the uplink.
//
// Topics (docs/topics.md, docs/operator.md), namespace NS:
//  - in: rt/NS/camera/left/image_raw, rt/NS/vsrover/servo/status, rt/NS/head/joint_states,
//    rt/NS/clock, rt/NS/vsrover/{servo,drive,sequence}/parameter_status,
//    rt/NS/vsrover/sequence/report, rt/NS/vsrover/sequence/panorama, rt/WORLD/truth (the
//    simulator's ground truth: the top-down trajectory; absent on a real rover);
//  - out: rt/NS/vsrover/designation, rt/NS/head/command,
//    rt/NS/vsrover/{servo,drive,sequence}/parameters.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "vsrover/console/console.h"
#include "vsrover/console/downlink.h"
#include "vsrover/console/link.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"

namespace vsr::console::detail {

/// See the file comment. Not thread-safe: the console locks around it.
class RoverLink {
 public:
  /// Creates the readers and writers for the rover in options.ns and its truth in
  /// options.worldNs (ns + "/sim" when empty); frames go down at options.imageRate as JPEG of
  /// options.jpegQuality. \throws transport::DdsError.
  RoverLink(const transport::Participant& participant, const ConsoleOptions& options);
  ~RoverLink();
  RoverLink(const RoverLink&) = delete;
  RoverLink& operator=(const RoverLink&) = delete;

  /// Takes what arrived: the clock first, then everything else pushed onto \p downlink at the
  /// time now() then says. Frames are thinned to the image rate, head angles to 10 per second;
  /// the head's status goes down when its rejected or dropped count or its last rejection
  /// changes, and at most 10 times a second when only its accepted count does.
  void receive(DelayLine<Down>& downlink);

  /// Rover time (s): the clock topic's time once one came, the wall clock since the link was
  /// made before.
  [[nodiscard]] double now() const;
  /// Whether now() is the rover's (simulated) clock.
  [[nodiscard]] bool simulated() const { return haveClock_; }

  /// Writes a designation.
  void writeDesignation(const robot::Designation& d);
  /// Writes a parameter set (YAML) to \p node ("servo", "drive" or "sequence") with the next
  /// revision after every one written or answered, and returns that revision.
  /// \throws std::out_of_range for another node.
  std::uint32_t sendParameters(std::string_view node, const std::string& yaml);
  /// Points the head (rad).
  void commandHead(double pan, double tilt);
  /// The pan-tilt's latest status as it arrived here (not delayed); none before one came.
  [[nodiscard]] std::optional<transport::HeadStatusReport> headStatus() const;
  /// vsr-drive's start-up parameters (its revision 0 answer; empty before it came). Seen as it
  /// arrives, not after the downlink delay: the console restores it after an emergency stop.
  [[nodiscard]] const std::string& driveStartupYaml() const { return driveStartupYaml_; }

 private:
  struct ParameterChannel;
  using SteadyClock = std::chrono::steady_clock;

  ConsoleOptions options_;
  transport::Topic<transport::ClockMsg> clockTopic_;
  transport::Topic<transport::ImageMsg> imageTopic_;
  transport::Topic<transport::ServoStatusMsg> statusTopic_;
  transport::Topic<transport::SimTruthMsg> truthTopic_;
  transport::Topic<transport::DesignationMsg> designationTopic_;
  transport::Topic<transport::ParametersMsg> reportTopic_;
  transport::Topic<transport::ImageMsg> panoramaTopic_;
  transport::Reader<transport::ClockMsg> clockReader_;
  transport::Reader<transport::ImageMsg> imageReader_;
  transport::Reader<transport::ServoStatusMsg> statusReader_;
  transport::Reader<transport::SimTruthMsg> truthReader_;
  transport::Reader<transport::ParametersMsg> reportReader_;
  transport::Reader<transport::ImageMsg> panoramaReader_;
  transport::Writer<transport::DesignationMsg> designationWriter_;
  transport::DdsPanTilt head_;
  std::map<std::string, std::unique_ptr<ParameterChannel>> parameters_;

  SteadyClock::time_point wall0_;
  bool haveClock_ = false;
  double simNow_ = 0.0;
  double lastImageIn_ = -1e300;
  double lastHeadIn_ = -1e300;
  std::optional<transport::HeadStatusReport> lastHeadStatus_;  // the latest sent down
  double lastHeadStatusIn_ = -1e300;
  std::string driveStartupYaml_;
};

}  // namespace vsr::console::detail
