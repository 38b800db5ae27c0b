// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Real-texture twelve-target capture sets with exactly known disparities (vsr-make-captures). It
/// made the shipped set before the simulator existed; the shipped set (data/calib/twelve-targets)
/// is now rendered by `vsr-sim capture-calibration` with the simulator's stereo cameras, and this
/// generator remains for capture sets with exactly known disparities (and region manifests).
///
/// Each target is a fronto-parallel board covered with a real texture (Debian-packaged imagery:
/// gravel, brick, grass, moon), placed so that its left-image point is at `pixel` and its right
/// image is displaced by the pinhole stereo relation
///
///     d = f * baseline / Z + d0,   f = (width / 2) / tan(hfov / 2)
///
/// then rolled about the right image's centre by the relative roll, shifted down by a small
/// vertical misalignment, and both images get Gaussian sensor noise. The measured distance in
/// the manifest carries a small measurement error. A distant target (a textured scene at
/// infinity, disparity d0) serves the roll estimation. Boards are sized in pixels to cover the
/// correlator window at every distance (a real calibration uses larger boards further away).
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/stereo/capture_set.h"

namespace vsr::calib {

/// The simulated stereo head.
struct SynthCamera {
  Size imageSize{640, 480};  ///< Image size. Default 640x480.
  double hfovDeg = 28.0;     ///< Horizontal field of view, degrees. Default 28 (the paper's).
  double vfovDeg = 26.0;     ///< Vertical field of view (informative). Default 26.
  double baselineM = 0.25;   ///< Baseline, metres. Default 0.25.
  double rollDeg = 0.6;      ///< Roll of the right image (CCW on screen), degrees. Default 0.6.
  double distantDisparityPx = 1.0;  ///< d0: disparity at infinity (slight convergence). Default 1.
  double verticalOffsetPx = 1.5;    ///< Right image shifted down by this many rows. Default 1.5.

  /// Focal length in pixels from the horizontal field of view.
  [[nodiscard]] double focalPx() const;
  /// The ideal disparity of a point at \p rangeM metres (d0 at infinity).
  [[nodiscard]] double disparityAt(double rangeM) const;
  /// Throws vsr::InvalidArgument naming the bad field.
  void validate() const;
};

/// What to generate.
struct SynthOptions {
  SynthCamera camera;
  /// Target distances, metres (+infinity for the distant target). Default: the twelve-target
  /// set 2, 2.5, 3, 3.5, 4, 5, 6, 7, 8, 9, 10 m and one distant target.
  std::vector<double> distances{2.0, 2.5, 3.0, 3.5, 4.0,  5.0,
                                6.0, 7.0, 8.0, 9.0, 10.0, std::numeric_limits<double>::infinity()};
  /// Board textures, used in turn (file names found by findDataFile()).
  std::vector<std::string> textures{"gravel.png", "brick.png", "grass.png"};
  /// Texture of the distant scene.
  std::string distantTexture = "moon.png";
  /// Board size in pixels (covers a 32x32 template at 128x120 plus the DoG margin). Default
  /// 240x200.
  Size boardPx{240, 200};
  /// Sensor noise, grey levels (one sigma). Default 1.0.
  double noiseSigma = 1.0;
  /// Relative error of the measured distances written to the manifest (one sigma). Default
  /// 0.002 (2 mm per metre: a tape or laser measure).
  double distanceNoise = 0.002;
  /// Random seed (noise, board placement, texture crops). Default 1.
  std::uint64_t seed = 1;
  /// Write "pixel" for each target (default); false writes a "region" around it instead.
  bool writePixels = true;
  /// Image file extension: ".jpg" (default: small files, with mild JPEG artefacts) or ".png".
  std::string imageExtension = ".jpg";
  /// JPEG quality when imageExtension is ".jpg". Default 90.
  int jpegQuality = 90;

  /// Throws vsr::InvalidArgument naming the bad field.
  void validate() const;
};

/// One generated stereo pair with its truth.
struct SynthTarget {
  std::string name;
  GrayImage left;
  GrayImage right;
  Point2d pixel;                  ///< Target point in the left image.
  double trueDistance = 0.0;      ///< Metres (inf for distant).
  double measuredDistance = 0.0;  ///< trueDistance with the measurement error.
  double trueDisparity = 0.0;     ///< d = f B / Z + d0, full-resolution pixels.
};

/// Renders the targets of \p options in memory (reads the textures).
/// \throws vsr::IoError when a texture cannot be found, vsr::InvalidArgument for bad options.
std::vector<SynthTarget> renderTargets(const SynthOptions& options);

/// Renders and writes a capture set into \p dir (created if needed): images and manifest.yaml.
/// Returns the capture set as written.
CaptureSet writeCaptureSet(const std::filesystem::path& dir, const SynthOptions& options,
                           const std::string& description);

/// Finds a Debian-packaged data file by name ("gravel.png", "aloeL.jpg") on the standard data
/// path (vsr::DataPath::standard(): $VSR_DEBIAN_DATA_DIR, the build's data cache, the installed
/// packages). \throws vsr::IoError naming the folders searched.
std::filesystem::path findDataFile(const std::string& name);

}  // namespace vsr::calib
