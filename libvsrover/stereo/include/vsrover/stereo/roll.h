// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Relative camera roll by the paper's procedure: rotate the right image over a range of
/// angles and keep the one at which distant targets (zero range information, so only the roll
/// and a constant disparity separate the two views) correlate best.
#pragma once

#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/stereo/range_correlator.h"

namespace vsr {

/// Options of the roll search.
struct RollOptions {
  /// Estimate the roll (default). false: use fixedDeg.
  bool estimate = true;
  /// Roll used when not estimating (or when no distant target exists), degrees. Default 0.
  double fixedDeg = 0.0;
  /// Angles searched: [-rangeDeg, +rangeDeg], degrees (0 < rangeDeg <= 20). Default 3.
  double rangeDeg = 3.0;
  /// Step, degrees (> 0, <= rangeDeg). Default 0.1. The estimate is the vertex of a
  /// least-squares parabola through the scores within fitWindowDeg of the best sample.
  double stepDeg = 0.1;
  /// Half-width of the parabola fit around the best sample, degrees (>= stepDeg). Default 0.6.
  double fitWindowDeg = 0.6;
  /// Correlate the distant targets at full resolution (default true): the roll belongs to the
  /// cameras, not to the working resolution, and full-resolution signs feel it five times more
  /// than 128x120 ones. The correlator's DoG windows are used. false: the correlator's front end.
  bool fullResolution = true;
  /// Template used on distant targets, pixels of the images correlated: larger templates feel
  /// the roll more. Clipped to what fits around the target point. Default 160x160.
  Size templateSize{160, 160};

  /// Throws vsr::InvalidArgument naming the bad field.
  void validate() const;
};

/// A stereo view of a distant target.
struct DistantView {
  std::string name;
  GrayView left;
  GrayView right;
  Point2d pixel;  ///< Target point in the left image, full-resolution pixels.
};

/// Score (summed normalised score over the distant targets) at one roll angle.
struct RollSample {
  double deg = 0.0;
  double score = 0.0;
};

/// Result of the roll search.
struct RollEstimate {
  double deg = 0.0;                  ///< The roll (right image relative to left, CCW on screen).
  bool estimated = false;            ///< false: fixedDeg was used.
  double bestScore = 0.0;            ///< Mean normalised score at the best sampled angle.
  double zeroScore = 0.0;            ///< Mean normalised score at 0 degrees.
  std::vector<RollSample> curve;     ///< Coarse and fine samples, by angle.
  std::vector<std::string> targets;  ///< Distant targets used.
  std::string note;                  ///< Why the roll was not estimated, if it was not.

  /// One line, e.g. "roll +0.62 deg from 1 distant target (score 0.871, 0.842 at 0 deg)".
  [[nodiscard]] std::string briefReport() const;
};

/// Searches the roll that maximises the correlation of \p views (at least one) with the
/// correlator \p base (its front end and band; its template size is replaced by
/// options.templateSize clipped to fit).
/// \throws vsr::InvalidArgument for invalid options or no views; vsr::SizeError for images
///         that do not fit.
RollEstimate estimateRoll(const std::vector<DistantView>& views, const RangeCorrelatorOptions& base,
                          const RollOptions& options = {});

}  // namespace vsr
