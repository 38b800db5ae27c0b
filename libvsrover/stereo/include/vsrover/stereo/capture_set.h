// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Calibration capture sets: a directory of stereo pairs of targets at measured distances and a
/// manifest that describes them (docs/calibration.md has the full description).
///
/// YAML manifest (`manifest.yaml`; the simulator writes the same format):
/// \code{.yaml}
///   format: vsrover-capture-1
///   description: "..."
///   image_size: [640, 480]
///   camera: {baseline_m: 0.25, hfov_deg: 28.0, vfov_deg: 26.0}   # informative, optional
///   targets:
///     - name: t01
///       left: t01_left.png        # relative to the manifest
///       right: t01_right.png
///       pixel: [321.5, 240.0]     # target point in the LEFT image, full-res px
///       # or region: [x, y, w, h] # search this region for the most textured patch
///       distance_m: 2.0           # measured distance; >= 50 or .inf = distant target
/// \endcode
/// CSV manifest (`manifest.csv`): a header line `name,left,right,x,y,distance_m`, then one line
/// per target (distance `inf` for a distant target); the image size is that of the first image.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"

namespace vsr {

/// Format tag of the YAML manifest.
inline constexpr const char* kCaptureFormat = "vsrover-capture-1";

/// Informative camera description (not used by the calibration).
struct CaptureCamera {
  double baselineM = 0.0;  ///< Baseline, metres.
  double hfovDeg = 0.0;    ///< Horizontal field of view, degrees.
  double vfovDeg = 0.0;    ///< Vertical field of view, degrees.
};

/// One target of a capture set.
struct CaptureTarget {
  std::string name;
  std::filesystem::path left;    ///< Left image (resolved against the manifest's folder).
  std::filesystem::path right;   ///< Right image.
  std::optional<Point2d> pixel;  ///< Target point in the left image, full-resolution pixels ...
  std::optional<Rect> region;    ///< ... or a region to search for the most textured patch.
  double distance = 0.0;         ///< Measured distance, metres (+infinity allowed).
};

/// A capture set.
struct CaptureSet {
  std::filesystem::path manifest;  ///< The manifest file it was read from (or is written to).
  std::string description;
  Size imageSize;  ///< Size of every image.
  std::optional<CaptureCamera> camera;
  std::vector<CaptureTarget> targets;
};

/// Reads a capture set from a directory (manifest.yaml, manifest.yml or manifest.csv in it) or
/// from a manifest file. Checks what can be checked without the images: required fields, types,
/// finite numbers, positive distances, unique names, pixel/region inside image_size.
/// \throws vsr::IoError (missing directory/manifest/unreadable file), vsr::ConfigError
///         (malformed YAML/CSV, missing or bad field: message names file, line and field).
CaptureSet loadCaptureSet(const std::filesystem::path& dirOrManifest);

/// Writes \p set as a YAML manifest to set.manifest (image paths are written relative to the
/// manifest's folder when they lie inside it), atomically (report::writeTextFile()).
/// \throws vsr::IoError when the file cannot be written.
void saveCaptureManifest(const CaptureSet& set);

}  // namespace vsr
