// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The expanding search pattern the tracker exposes after losing its target.
#pragma once

#include "vsrover/core/geometry.h"
#include "vsrover/track/tracker_options.h"

namespace vsr {

/// A square spiral of points around the origin, ring by ring: index 0 is (0, 0); ring r >= 1
/// holds the 8 r points at Chebyshev distance r, starting right of the centre and going round
/// counter-clockwise on screen (right, up, left, down). Points are in units of the pattern step.
class SearchPattern {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit SearchPattern(const SearchPatternOptions& options = {});

  [[nodiscard]] const SearchPatternOptions& options() const { return options_; }
  /// Number of points: (2 rings + 1)^2.
  [[nodiscard]] int size() const;
  /// Point \p index (0 .. size() - 1) in step units (x right, y down). Indices past the end wrap
  /// round to the start (the search goes on).
  [[nodiscard]] Point2d unitOffset(int index) const;
  /// Point \p index in pixels for an image of \p imageSize (step * width, step * height).
  [[nodiscard]] Point2d pixelOffset(int index, Size imageSize) const;
  /// Pattern index reached after \p cycles cycles of search (dwellCycles per point).
  [[nodiscard]] int indexAt(long cycles) const;

 private:
  SearchPatternOptions options_;
};

}  // namespace vsr
