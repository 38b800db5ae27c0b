// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A stereo camera made of image files (vsr-camera --backend files): replays a captured
/// sequence, e.g. one `vsr-sim render` wrote, at a given rate, stamped with the realtime clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "vsrover/robot/interfaces.h"

namespace vsr::devices {

/// Left/right file pairs in replay order.
using FilePairs = std::vector<std::pair<std::filesystem::path, std::filesystem::path>>;

/// The pairs of a folder written by `vsr-sim render` and the like: every NAME_left.EXT with its
/// NAME_right.EXT, sorted by name. \throws vsr::IoError when the folder is missing, a left image
/// has no right partner, or there is no pair at all.
FilePairs pairsInFolder(const std::filesystem::path& dir);

/// The files matching two glob patterns, sorted by name; both must match the same number.
/// \throws vsr::IoError naming the pattern.
FilePairs pairsFromGlobs(const std::string& leftPattern, const std::string& rightPattern);

/// The pinhole model for images of \p width x \p height spanning \p hfovDeg x \p vfovDeg, with
/// the principal point at the image centre.
robot::CameraModel modelFromFov(int width, int height, double hfovDeg, double vfovDeg,
                                double baseline);

/// robot::StereoCamera over image files: grab() returns the next pair once it is due (one every
/// 1/rate seconds), stamped with the realtime clock. Images are read as 8-bit grey when
/// grabbed (vsrover/imageio/image_file.h, default budget); a file that cannot be read, is
/// truncated or corrupt, or whose size differs from the model's, is an error.
class FileStereoCamera : public robot::StereoCamera {
 public:
  /// \throws vsr::InvalidArgument for a rate outside 0.01 .. 1000 Hz or no pairs.
  FileStereoCamera(FilePairs pairs, const robot::CameraModel& model, double rate, bool loop);
  [[nodiscard]] robot::CameraModel model() const override { return model_; }
  /// \throws vsr::IoError for an unreadable, truncated or corrupt file, vsr::SizeError for a
  /// wrong image size or one over the pixel budget.
  bool grab(robot::StereoFrame& frame, double timeoutSeconds) override;
  /// All pairs were returned (never true with loop).
  [[nodiscard]] bool finished() const { return !loop_ && next_ >= pairs_.size(); }

 private:
  FilePairs pairs_;
  robot::CameraModel model_;
  std::chrono::steady_clock::duration period_;
  bool loop_;
  std::size_t next_ = 0;
  std::uint64_t sequence_ = 0;
  std::chrono::steady_clock::time_point due_;
};

}  // namespace vsr::devices
