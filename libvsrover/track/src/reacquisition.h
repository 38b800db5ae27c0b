// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: losing the target (counting misses) and finding it again (the expanding
// search pattern the control layer follows, and a whole-image search every cycle).
#pragma once

#include "level_search.h"
#include "pose_refinement.h"
#include "template_levels.h"
#include "template_refresh.h"

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/track/search_pattern.h"
#include "vsrover/track/track_result.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::detail {

// The options and the parts must outlive it.
class Reacquisition {
 public:
  Reacquisition(const TrackerOptions& options, TemplateLevels& levels, LevelSearch& search,
                TemplateRefresh& refresher)
      : options_(options),
        levels_(levels),
        search_(search),
        refresher_(refresher),
        pattern_(options.loss.pattern) {}
  Reacquisition(const Reacquisition&) = delete;
  Reacquisition& operator=(const Reacquisition&) = delete;

  // Loss counting: the state of a tracking cycle that ends the `misses`-th miss in a row.
  [[nodiscard]] TrackState stateAfterMisses(int misses) const;

  // The target was designated at `p`.
  void restart(Point2d p);
  // A tracking cycle ended at `position` in `state`; the search pattern starts afresh on the
  // cycle the target is lost.
  void noteTracked(Point2d position, TrackState state);

  // One cycle of the search after loss, from the previous result `prev`, at predicted position
  // `pred` and pose (s, r): a whole-image search with the current template, the designation and
  // (roll free) rolled designation templates; a sighting that passes the strict test is refined
  // on the foveal level and restarts the templates from the designation at the re-acquired pose
  // (refreshed, anchored). Otherwise the result is kSearching at `pred`, one more miss.
  TrackResult search(const GrayView& img, const TrackResult& prev, Point2d pred, double s, double r,
                     PoseFreedom freedom);

  // The search pattern's current point: where the target was last seen plus the pattern's
  // offset for an image of size `image`.
  [[nodiscard]] Point2d target(Size image) const;
  // Index of the search pattern's current point.
  [[nodiscard]] int step() const;

 private:
  const TrackerOptions& options_;
  TemplateLevels& levels_;
  LevelSearch& search_;
  TemplateRefresh& refresher_;
  SearchPattern pattern_;
  long searchCycles_ = 0;
  Point2d lastSeen_;
};

}  // namespace vsr::detail
