// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The stereo camera over DDS: CameraServer (device side, run by vsr-camera and vsr-world)
/// publishes frames from any robot::StereoCamera, and DdsStereoCamera (controller side)
/// implements robot::StereoCamera.
///
/// Topics: sensor_msgs/Image mono8 on `camera/left/image_raw` and `camera/right/image_raw`
/// (best-effort, keep-last 1: a late frame is worth less than the next one), the two images of
/// one pair carrying the same header stamp (capture time, robot clock); sensor_msgs/CameraInfo
/// on `camera/left/camera_info` and `camera/right/camera_info` (latched; the right one carries
/// the baseline as P[3] = -fx * baseline).
///
/// The client pairs left and right by stamp and returns only pairs newer than the last one;
/// StereoFrame::sequence counts the pairs this client returned (a dropped frame shows as a gap
/// in StereoFrame::time, not in the sequence).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "vsrover/config/yaml.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/waitset.h"

namespace vsr::transport {

/// CameraServer options. The two fault drills exist for tests and robustness drills.
struct CameraServerOptions {
  std::string leftFrameId = "camera_left";    ///< header.frame_id of the left images.
  std::string rightFrameId = "camera_right";  ///< header.frame_id of the right images.
  /// Drop every Nth frame handed over (0: none; 2 .. 1000). Default 0.
  int dropEvery = 0;
  /// Publish each frame this long after it was handed over (s, 0 .. 5). Default 0.
  double delay = 0.0;
  /// Frames held back for the delay at most (1 .. 100; older ones are dropped). Default 8.
  int maxQueue = 8;
  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Reads the run-time parameters of vsr-camera (node `camera`: `drop_every`, `delay`, the fault
/// drills) over \p o and validates the result. \throws vsr::ConfigError (unknown key, bad
/// value), vsr::InvalidArgument (out of range).
void readCameraRuntimeParameters(const config::Node& n, CameraServerOptions& o);
/// The run-time parameters of \p o as YAML (`drop_every`, `delay`, `max_queue`).
[[nodiscard]] std::string toYaml(const CameraServerOptions& o);

/// The device side. Single-threaded.
class CameraServer {
 public:
  /// Publishes the camera infos of \p model at once (latched).
  /// \throws vsr::InvalidArgument, DdsError.
  CameraServer(const Participant& participant, const robot::CameraModel& model,
               const CameraServerOptions& options = {}, std::string_view ns = "");
  /// Hands over one frame (its images must match the model's size): published now, or queued
  /// for the delay, or dropped by the drill. \throws vsr::SizeError for a wrong image size.
  void publish(const robot::StereoFrame& frame);
  /// Publishes the queued frames that are due; returns the seconds until the next is due
  /// (1 when none is queued).
  double process();
  [[nodiscard]] std::uint64_t published() const { return published_; }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }
  [[nodiscard]] const robot::CameraModel& model() const { return model_; }
  [[nodiscard]] const CameraServerOptions& options() const { return options_; }
  /// Changes the fault drills (dropEvery, delay, maxQueue; the frame ids stay) from the next
  /// frame on; frames already queued keep their due times. \throws vsr::InvalidArgument (then
  /// nothing changes).
  void setDrills(const CameraServerOptions& options);
  /// Readers matched on the left image topic.
  [[nodiscard]] int subscribers() const;

 private:
  using Clock = std::chrono::steady_clock;
  void send(const robot::StereoFrame& frame);
  robot::CameraModel model_;
  CameraServerOptions options_;
  Topic<ImageMsg> leftTopic_;
  Topic<ImageMsg> rightTopic_;
  Topic<CameraInfoMsg> leftInfoTopic_;
  Topic<CameraInfoMsg> rightInfoTopic_;
  Writer<ImageMsg> leftWriter_;
  Writer<ImageMsg> rightWriter_;
  Writer<CameraInfoMsg> leftInfoWriter_;
  Writer<CameraInfoMsg> rightInfoWriter_;
  std::deque<std::pair<Clock::time_point, robot::StereoFrame>> queue_;
  std::uint64_t handed_ = 0;
  std::uint64_t published_ = 0;
  std::uint64_t dropped_ = 0;
};

/// Timing of the last pair DdsStereoCamera::grab() returned.
struct GrabTiming {
  /// Arrival of the later image minus its source timestamp (s): the transport's latency.
  double transportLatency = 0.0;
  /// Arrival minus the capture stamp (s; meaningful when both use the realtime clock).
  double age = 0.0;
};

struct DdsStereoCameraOptions {
  std::string ns;  ///< Namespace of the camera's topics. Default empty.
};

/// robot::StereoCamera over DDS. grab() is meant for one thread; model() for any.
class DdsStereoCamera : public robot::StereoCamera {
 public:
  explicit DdsStereoCamera(const Participant& participant,
                           const DdsStereoCameraOptions& options = {});
  /// From the camera infos. \throws DdsError when none arrived yet (waitForServer) or they
  /// disagree.
  [[nodiscard]] robot::CameraModel model() const override;
  bool grab(robot::StereoFrame& frame, double timeoutSeconds) override;
  /// Waits until both camera infos arrived.
  bool waitForServer(double timeoutSeconds) const;
  [[nodiscard]] const GrabTiming& lastTiming() const { return timing_; }
  /// Images refused (wrong encoding or inconsistent size), since construction.
  [[nodiscard]] std::uint64_t malformed() const { return malformed_; }
  /// Why the last image was refused.
  [[nodiscard]] const std::string& lastError() const { return lastError_; }

 private:
  struct Half {
    double stamp = 0.0;
    dds_time_t source = 0;
    GrayImage image;
  };
  void pollInfo() const;
  void takeImages();
  bool pair(robot::StereoFrame& frame);
  Topic<ImageMsg> leftTopic_;
  Topic<ImageMsg> rightTopic_;
  Topic<CameraInfoMsg> leftInfoTopic_;
  Topic<CameraInfoMsg> rightInfoTopic_;
  Reader<ImageMsg> leftReader_;
  Reader<ImageMsg> rightReader_;
  Reader<CameraInfoMsg> leftInfoReader_;
  Reader<CameraInfoMsg> rightInfoReader_;
  WaitSet waitset_;
  std::deque<Half> left_;
  std::deque<Half> right_;
  double lastStamp_ = -1e300;
  std::uint64_t sequence_ = 0;
  GrabTiming timing_;
  std::uint64_t malformed_ = 0;
  std::string lastError_;
  mutable std::mutex infoMutex_;
  mutable std::optional<robot::CameraModel> model_;
  mutable std::string modelError_;
  mutable bool haveLeftInfo_ = false;
  mutable bool haveRightInfo_ = false;
  mutable CameraInfoMsg leftInfo_{};  // fixed-size fields only (no strings, no sequences)
  mutable CameraInfoMsg rightInfo_{};
};

}  // namespace vsr::transport
