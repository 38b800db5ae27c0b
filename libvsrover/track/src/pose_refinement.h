// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: estimating the target's pose (roll and scale against the designation) on
// the coarse level by searching and probing templates rebuilt for other poses.
#pragma once

#include <optional>

#include "level_search.h"
#include "template_levels.h"

#include "vsrover/core/geometry.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::detail {

// The pose axes the tracker estimates itself this cycle: the option is on and no hint gives it.
struct PoseFreedom {
  bool roll = false;
  bool scale = false;
};

// Roll and scale searches and refinements. All poses are (s, r): magnification against the
// designation and roll in degrees; `c` and `radius` say where the coarse level is searched.
// The options, levels and search must outlive it.
class PoseRefiner {
 public:
  PoseRefiner(const TrackerOptions& options, TemplateLevels& levels, LevelSearch& search)
      : options_(options), levels_(levels), search_(search) {}
  PoseRefiner(const PoseRefiner&) = delete;
  PoseRefiner& operator=(const PoseRefiner&) = delete;

  // The bank on a score decay: rolls in steps over the roll range (refined by half a step and a
  // parabola), then scale / step and scale * step (refined by a parabola), with templates from
  // the current source. Returns the best sighting (`current` when no pose beats it) and updates
  // (s, r), the scale clamped to the allowed range.
  Sighting bankSearch(Point2d c, int radius, double& s, double& r, const Sighting& current,
                      PoseFreedom freedom);

  // The probes on a mild decay (an approach, a small roll): the current template's pose moved by
  // half a scale step (in log) and half a roll step each way around the sighting `c`, a
  // parabola on each axis, moves of half a probe step at most and only on evidence above the
  // scores' noise. When the moved pose scores at least as well, updates `c` and (s, r) and
  // returns the probed scale; otherwise leaves the current template built for (s, r).
  std::optional<double> refineOnMildDecay(Sighting& c, double& s, double& r, PoseFreedom freedom);

  // Refines (s, r) against the designation around camera point `c` (radius `rad`) of the coarse
  // level: a parabola through the anchor scores at s / sqrt(step), s, s * sqrt(step) (and
  // r -+ step / 4 when there is some roll; up to three such moves with `thoroughRoll`). Returns
  // the anchor sighting at the refined pose.
  Sighting refineAnchorPose(Point2d c, int rad, double& s, double& r, bool thoroughRoll,
                            PoseFreedom freedom);

 private:
  const TrackerOptions& options_;
  TemplateLevels& levels_;
  LevelSearch& search_;
};

}  // namespace vsr::detail
