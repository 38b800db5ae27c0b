// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What one tracking cycle reports, and the designation summary.
#pragma once

#include <optional>
#include <string>

#include "vsrover/core/geometry.h"

namespace vsr {

/// State of the tracker after a cycle.
enum class TrackState {
  kIdle,       ///< Not initialised (no designation yet).
  kTracking,   ///< Target found with a good score.
  kWeak,       ///< Target found with a low score, or missed fewer than lossCount times in a row
               ///< (the position is then the prediction).
  kLost,       ///< Missed lossCount times in a row: this is the cycle the target was lost.
  kSearching,  ///< Lost and looking for it (whole-image search, expanding search pattern).
};

/// "idle", "tracking", "weak", "lost", "searching".
std::string trackStateName(TrackState s);

/// Which level gave the position of a cycle.
enum class TrackLevel {
  kNone,    ///< No sighting (position is the prediction).
  kCoarse,  ///< The subsampled (128x120) template.
  kFoveal,  ///< The full-resolution foveal template.
};

/// "none", "coarse", "foveal".
std::string trackLevelName(TrackLevel l);

/// Result of one tracking cycle.
struct TrackResult {
  TrackState state = TrackState::kIdle;
  /// Target position, full-resolution image pixels (sub-pixel; pixel centres at integers). When
  /// the target was not seen this cycle it is the prediction.
  Point2d position;
  /// Normalised correlation score of the sighting (0.5 unrelated, 1 perfect); 0 when missed.
  double score = 0.0;
  /// Score of the coarse level (0 when it did not find the target).
  double coarseScore = 0.0;
  /// Score of the foveal level (0 when off or not accepted).
  double fovealScore = 0.0;
  TrackLevel level = TrackLevel::kNone;
  /// Estimated magnification relative to the designation (1 at designation).
  double scale = 1.0;
  /// Estimated roll of the image content relative to the designation, degrees,
  /// counter-clockwise on screen positive.
  double rollDeg = 0.0;
  /// Consecutive cycles without a sighting.
  int misses = 0;
  /// Whether the template was refreshed this cycle, and whether the refresh position came from
  /// the designation (anchored).
  bool refreshed = false;
  bool anchored = false;
  /// Whether a roll/scale bank or a whole-image search ran this cycle.
  bool bankSearched = false;
  bool wholeImageSearched = false;
  /// Cycle number (0 = the designation).
  long cycle = 0;
  /// Time spent in the cycle, microseconds (steady clock).
  double micros = 0.0;
};

/// What the tracker found out about a designated patch.
struct DesignationReport {
  Point2d position;                   ///< Designated pixel (full resolution).
  double coarseStrongFraction = 0.0;  ///< Texture of the coarse template (see texture.h).
  double coarseSignBalance = 0.0;
  /// Second-peak ratio of the coarse template over the whole designation image (near 1: the
  /// feature has look-alikes, false positives are likely).
  double ambiguity = 0.0;
  /// Whether the foveal level is in use, and why not when it is not.
  bool fovealActive = false;
  std::string fovealReason;
  /// Camera pixels per foveal sign pixel chosen at designation (1 = full resolution; coarser for
  /// a patch without fine texture).
  double fovealPixel = 1.0;
};

}  // namespace vsr
