// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: the searches of the tracker's levels (a window around a predicted position,
// or the whole image) and the tests that make a correlation peak a sighting of the target.
#pragma once

#include <optional>

#include "template_levels.h"

#include "vsrover/core/geometry.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/correlate/match.h"
#include "vsrover/correlate/sign_template.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::detail {

// Search radius meaning "the whole image".
inline constexpr int kWholeImage = -1;

// A correlation result in camera coordinates.
struct Sighting {
  bool searched = false;
  Point2d pos;
  double score = 0.0;
  double ratio = 0.0;
  bool whole = false;
};

// Searches templates in the sign images of a TemplateLevels (both must outlive it, as must the
// options).
class LevelSearch {
 public:
  LevelSearch(const TrackerOptions& options, const TemplateLevels& levels)
      : options_(options), levels_(levels) {}
  LevelSearch(const LevelSearch&) = delete;
  LevelSearch& operator=(const LevelSearch&) = delete;

  // Radius of the coarse search window around the prediction after `misses` misses in a row,
  // coarse sign pixels: widened per miss, or kWholeImage every cycle (search.radius 0).
  [[nodiscard]] int windowRadius(int misses) const;
  // Searches `t` in the coarse sign image around camera point `c` (radius in sign pixels, or
  // kWholeImage). Not searched when the window has no valid anchor.
  Sighting coarse(const SignTemplate& t, Point2d c, int radius);
  // Searches `t` in the last foveal window (TemplateLevels::prepareFoveal()) around camera point
  // `c` (radius in foveal sign pixels).
  Sighting foveal(const SignTemplate& t, Point2d c, int radius);

  // A sighting in a search window: the operator's minimum score.
  [[nodiscard]] bool acceptNormal(const Sighting& s) const;
  // A sighting among many hypotheses (whole image, re-acquisition): a higher score and a clear
  // second peak.
  [[nodiscard]] bool acceptStrict(const Sighting& s) const;
  // A whole-image fallback sighting while tracking: strict, and within maxJump of `pred`.
  [[nodiscard]] bool acceptFallback(const Sighting& w, Point2d pred) const;
  // A foveal sighting next to the coarse one at `coarsePos`: normal score, and within the
  // levels' allowed disagreement.
  [[nodiscard]] bool acceptFovealNear(const Sighting& f, Point2d coarsePos) const;
  // A foveal sighting without a coarse one to vet it: the stricter score.
  [[nodiscard]] bool acceptFovealAlone(const Sighting& f) const;

 private:
  [[nodiscard]] SearchOptions searchOptions(std::optional<Rect> window) const;
  // Sub-pixel offset of a peak from its two neighbours (the correlator's methods).
  [[nodiscard]] double subpixel(double left, double centre, double right) const;
  // Consistency with the prediction: when the window's best peak lies away from the predicted
  // anchor position `q` but a local maximum within 1.5 pixels of it scores almost as well
  // (periodic texture, look-alikes), the near one is kept. Works on the last search's surface.
  void preferNear(Match& m, Point2d q) const;

  const TrackerOptions& options_;
  const TemplateLevels& levels_;
  Correlator correlator_;
};

// Distance between two camera points.
double distance(Point2d a, Point2d b);

}  // namespace vsr::detail
