// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A simulated stereo calibration capture: textured target boards at known distances (the
/// paper's twelve targets, about 2 to 12 m) plus distant targets (>= 50 m, zero disparity for
/// the roll calibration), each photographed with the head pointed at it, written as PNG (or
/// JPEG) pairs with a manifest in the calibration app's format (vsrover-capture-1):
///
/// \code{.yaml}
///   format: vsrover-capture-1
///   description: "..."
///   image_size: [640, 480]
///   camera: {baseline_m: 0.25, hfov_deg: 28.0, vfov_deg: 26.0}   # informative
///   targets:
///     - name: t01
///       left: t01_left.png        # relative to the manifest
///       right: t01_right.png
///       pixel: [321.5, 240.0]     # target point in the LEFT image, full-resolution pixels
///       distance_m: 2.0           # from the left camera's optical centre
/// \endcode
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/sim/simulator.h"

namespace vsr::sim {

/// What to capture.
struct CaptureOptions {
  int targets = 12;      ///< Near targets (2 .. 100). Default 12 (the paper's).
  double nearest = 2.0;  ///< Distance of the nearest target (m, >= 0.5). Default 2.
  double farthest =
      12.0;  ///< Distance of the farthest near target (m, > nearest, < 50). Default 12.
  int distantTargets = 1;  ///< Targets at >= 50 m (0 .. 10). Default 1.
  double distantDistance =
      150.0;  ///< Distance of the (first) distant target (m, >= 50). Default 150.
  /// The target point lands up to this many pixels away from the image centre (seeded). Default 60.
  double maxOffsetPixels = 60.0;
  std::uint64_t seed = 1;           ///< Seed of offsets, textures and sensor noise.
  std::string imageFormat = "png";  ///< "png" (lossless) or "jpg" (smaller files).
  int jpegQuality = 90;             ///< JPEG quality (50 .. 100). Default 90.
  std::string description;          ///< Manifest description (empty: a generated one).

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// One captured target.
struct CaptureTarget {
  std::string name;  ///< t01, t02, ... and far1, far2, ...
  std::string left;  ///< Image file names, relative to the manifest.
  std::string right;
  Point2d pixel;           ///< True pixel of the target point in the left image.
  double distance = 0.0;   ///< True distance from the left camera's optical centre (m).
  double disparity = 0.0;  ///< True disparity left x - right x (px), for reference.
};

/// Renders the capture set into \p dir (created) and writes dir/manifest.yaml. Rover, head,
/// cameras (including misalignment and noise), lighting and renderer come from \p options (a
/// scenario's), the world is a flat calibration range with textured boards (skimage's gravel,
/// moon and grass, files found through \p path, and procedural cobbles).
/// \throws vsr::InvalidArgument for invalid options; vsr::IoError when files cannot be written
/// or textures found.
std::vector<CaptureTarget> writeCaptureSet(const std::filesystem::path& dir,
                                           const CaptureOptions& capture,
                                           const SimulatorOptions& options, const DataPath& path);

}  // namespace vsr::sim
