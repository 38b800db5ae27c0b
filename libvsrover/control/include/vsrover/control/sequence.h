// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// On-board command sequences: uploaded in one command cycle, executed by vsr-servo
/// without the operator. The paper's operators, under a 6-minute delay, spent extra cycles
/// asking for pictures after each approach; a sequence does it on board:
///
/// \code{.yaml}
///   id: 7                     # above every designation id used so far
///   steps:
///     - approach: {u: 331.5, v: 204.0, time: 12.3, stopping_distance: 0}   # designate and drive
///     - panorama: {pan_deg: [-60, -30, 0, 30, 60], tilt_deg: -10, settle: 0.5}
///     - report: {}
/// \endcode
///
///  - approach: a designation (id = the sequence's id, action APPROACH) handed to the node with
///    the node's rules (stamp, texture, ...); the step ends when the servo arrives or aborts
///    (a loss it could not recover), or at once when the designation is refused;
///  - panorama: the node is released (idle: it commands nothing), the head points at each pan
///    angle in turn (tilt fixed), and after the head has settled the frame of that cycle is
///    taken (takeFrames()); an angle the head does not reach in `timeout` (simulated s) is skipped
///    and named in the report;
///  - report: a YAML report (outcome, reason, final range, images taken, skipped angles) is
///    made (takeReport()).
///  - `release: true` instead of steps: the node is released (a finished designation no longer
///    holds the head), nothing else; the console sends it before look-around commands.
///
/// No DDS in here: vsr-servo takes the uploads and publishes the frames (label "sequence 7
/// image 2/5 pan 30.0 tilt -10.0") and the report through transport::SequenceChannel
/// (vsrover/transport/sequence_channel.h, which names the topics).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/config/yaml.h"
#include "vsrover/control/servo_node.h"
#include "vsrover/core/image.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/robot/operator.h"

namespace vsr::control {

/// The panorama step: one frame per pan angle, the tilt fixed.
struct PanoramaStep {
  std::vector<double> panDeg{-60.0, -30.0, 0.0, 30.0, 60.0};  ///< 1 .. 36 angles, each finite.
  double tiltDeg = -10.0;  ///< Tilt of every frame (deg, finite).
  double settle = 0.5;     ///< Simulated s to wait after the head reached an angle (0 .. 10).
  double tolerance = 0.5;  ///< Reached: within this many degrees on both axes (0.01 .. 10).
  double timeout = 20.0;   ///< Give up on an angle after this many simulated s (0.5 .. 300).
};

/// A parsed sequence: each step at most once, in this order.
struct Sequence {
  std::uint32_t id = 0;                        ///< > 0; also the approach designation's id.
  bool release = false;                        ///< Release the node only.
  std::optional<robot::Designation> approach;  ///< The approach step (action kApproach).
  std::optional<PanoramaStep> panorama;        ///< The panorama step.
  bool report = false;                         ///< Publish a report at the end.
};

/// Parses a sequence (the YAML above). \throws vsr::ConfigError naming the field.
Sequence parseSequence(const config::Node& root);

/// One panorama frame to publish.
struct PanoramaFrame {
  double time = 0.0;  ///< Capture time (s).
  std::string label;  ///< "sequence 7 image 2/5 pan 30.0 tilt -10.0" (the head where it was).
  GrayImage image;    ///< The left image.
};

/// Runs one sequence at a time on the node. Not thread-safe: vsr-servo's loop calls it.
class SequenceExecutor {
 public:
  /// \p node and \p devices (the head) must outlive the executor.
  SequenceExecutor(ServoNode& node, const robot::Devices& devices);

  /// Starts \p s. Returns the designation the program hands to the node (the approach step),
  /// if any. \throws vsr::InvalidArgument when a sequence is running (a release is always taken).
  std::optional<robot::Designation> start(const Sequence& s);
  /// After each control cycle: advances the sequence.
  void afterCycle(const CycleRecord& record);
  /// Frames taken since the last call.
  std::vector<PanoramaFrame> takeFrames();
  /// The report once the sequence ended (YAML), once.
  std::optional<std::string> takeReport();
  [[nodiscard]] bool busy() const { return phase_ != Phase::kIdle; }
  /// "idle", "approach", "panorama 2/5", ...
  [[nodiscard]] std::string describe() const;

 private:
  enum class Phase { kIdle, kApproach, kPanorama };
  void startPanorama(double now);
  void finish(double now);

  ServoNode& node_;
  robot::Devices devices_;
  Sequence seq_;
  Phase phase_ = Phase::kIdle;
  std::string outcome_;  // of the approach
  std::string reason_;
  double finalRange_ = 0.0;
  std::size_t shot_ = 0;
  double shotStart_ = 0.0;
  std::optional<double> reachedAt_;
  std::vector<std::string> skipped_;
  int taken_ = 0;
  double started_ = 0.0;
  bool sawAccepted_ = false;
  std::vector<PanoramaFrame> frames_;
  std::optional<std::string> report_;
};

}  // namespace vsr::control
