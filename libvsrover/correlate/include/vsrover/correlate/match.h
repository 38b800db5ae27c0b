// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What a template search returns.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"

namespace vsr {

/// A correlation peak: anchor position (sign-image pixels) and score (agreeing bits).
struct Peak {
  int x = 0;
  int y = 0;
  int score = 0;
};

/// Sub-pixel refinement of the best peak, applied to each axis independently.
enum class SubpixelMethod {
  kNone,         ///< Integer peak only.
  kParabola,     ///< Parabola through the peak and its two neighbours.
  kEquiangular,  ///< Two lines of equal and opposite slope (a "V"), exact for a triangular peak.
};

/// "none", "parabola" or "equiangular"; parseSubpixelMethod() throws vsr::InvalidArgument.
std::string subpixelMethodName(SubpixelMethod m);
SubpixelMethod parseSubpixelMethod(const std::string& name);

/// Result of Correlator::search().
struct Match {
  Peak best;  ///< Highest score; ties go to the first in row-major order.
  /// Refined position of the best anchor (sign-image pixels). Equal to best on an axis where the
  /// peak lies on the edge of the searched window (no neighbour to fit).
  Point2d position;
  bool refinedX = false;  ///< Whether the x coordinate was refined.
  bool refinedY = false;  ///< Whether the y coordinate was refined.
  int maxScore = 0;       ///< Perfect score (template width * height).
  /// Highest local maximum outside the exclusion radius of the best peak (Chebyshev distance),
  /// std::nullopt when the searched window has none.
  std::optional<Peak> second;
  int exclusionRadius = 0;  ///< Radius used for the second peak.
  Rect searched;            ///< Anchor positions searched (the window after clipping).

  /// best.score / maxScore, in [0, 1]; 0.5 is what unrelated patterns score.
  [[nodiscard]] double normalizedScore() const {
    return maxScore > 0 ? static_cast<double>(best.score) / maxScore : 0.0;
  }
  /// second.score / best.score (0 without a second peak): near 1 means ambiguous.
  [[nodiscard]] double ratio() const {
    return second && best.score > 0 ? static_cast<double>(second->score) / best.score : 0.0;
  }
  /// best.score - second.score in bits (best.score without a second peak).
  [[nodiscard]] int margin() const { return best.score - (second ? second->score : 0); }
};

/// Scores at every searched anchor position: scores(i, j) belongs to anchor
/// (anchors.x + i, anchors.y + j).
struct CorrelationSurface {
  Rect anchors;                ///< Anchor positions covered.
  int maxScore = 0;            ///< Perfect score.
  Image<std::int32_t> scores;  ///< anchors.width x anchors.height.

  /// Score at anchor (ax, ay), which must lie inside `anchors`.
  [[nodiscard]] std::int32_t at(int ax, int ay) const {
    return scores(ax - anchors.x, ay - anchors.y);
  }
};

}  // namespace vsr
