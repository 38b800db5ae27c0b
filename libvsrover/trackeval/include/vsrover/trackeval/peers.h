// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The trackers compared by vsr-track-eval, behind one interface: this library's tracker (paper
/// preset and default), OpenCV matchTemplate NCC with the paper's refresh policy (at 128x120 like
/// the paper, and at full resolution), OpenCV CSRT and KCF (opencv_contrib), and ViSP's
/// vpTemplateTracker (ZNCC, inverse compositional, scale-rotation-translation warp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vsr::trackeval {

/// A tracker of one designated point.
class PeerTracker {
 public:
  virtual ~PeerTracker() = default;
  /// Short identifier (e.g. "sign-default").
  [[nodiscard]] virtual std::string id() const = 0;
  /// Human-readable name for tables and plots.
  [[nodiscard]] virtual std::string label() const = 0;
  /// Designates \p point in \p frame (CV_8UC1). Returns false when the tracker refuses it.
  virtual bool init(const cv::Mat& frame, cv::Point2d point) = 0;
  /// Tracks in the next frame: sets \p point and returns whether the tracker still holds the
  /// target (false: it reports loss; \p point is then its last guess).
  virtual bool update(const cv::Mat& frame, cv::Point2d& point) = 0;
  /// Seconds the last update() spent in the tracker itself, excluding conversions of the frame
  /// to the tracker's input type; negative when the whole update() counts.
  [[nodiscard]] virtual double lastTrackerSeconds() const { return -1.0; }
};

/// Identifiers of every tracker, in report order.
std::vector<std::string> trackerIds();
/// Makes a tracker by identifier; "sign-yaml:FILE" is this library's tracker configured by a YAML
/// file (vsrover/track/tracker_yaml.h), for ablations. \throws vsr::InvalidArgument naming an
/// unknown id, vsr::ConfigError / vsr::IoError for a bad file.
std::unique_ptr<PeerTracker> makeTracker(const std::string& id);

}  // namespace vsr::trackeval
