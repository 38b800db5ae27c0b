// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: replacing the templates by ones cut from the current image, at a position
// (and pose) measured against the designation when anchored.
#pragma once

#include <optional>

#include "level_search.h"
#include "pose_refinement.h"
#include "scale_history.h"
#include "template_levels.h"

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::detail {

// One refresh to make.
struct RefreshRequest {
  Point2d position;        // the cycle's position
  Point2d coarsePosition;  // the coarse level's position (where the coarse anchor is searched)
  // `position` is the foveal level's result. Unless a roll jolt was just found (thoroughRoll),
  // the foveal anchor is then searched around it, and the coarse anchor does not move it while
  // the foveal anchor is usable (sharp and textured): a coarse template of a feature that is
  // small in the image holds mostly the ground around and behind it, at other depths, and as the
  // rover approaches that parallax biases the coarse peaks (the coarse anchor, rebuilt for the
  // feature's scale, by up to its whole allowed shift) while the foveal window sits on the
  // feature itself.
  bool fovealPosition = false;
  bool anchored = false;       // measure against the designation first
  double anchorWeight = 1.0;   // fraction of the anchor's correction applied
  bool requireAnchor = false;  // refresh only when the anchor confirms the position
  bool thoroughRoll = false;   // refine the roll in several moves (PoseRefiner)
  long cycle = 0;              // the cycle's number (for the scale measurements)
  PoseFreedom freedom;
};

// What a refresh did.
struct Refreshed {
  Point2d position;       // where the templates were cut
  bool anchored = false;  // the designation confirmed (or set) that position
};

// Makes refreshes and counts the cycles since the last one. The options and the parts must
// outlive it.
class TemplateRefresh {
 public:
  TemplateRefresh(const TrackerOptions& options, TemplateLevels& levels, LevelSearch& search,
                  PoseRefiner& poses, ScaleHistory& scales)
      : options_(options), levels_(levels), search_(search), poses_(poses), scales_(scales) {}
  TemplateRefresh(const TemplateRefresh&) = delete;
  TemplateRefresh& operator=(const TemplateRefresh&) = delete;

  // Refreshes both levels' templates from `img` (pose s, r). Anchored, it first measures the
  // position (and, when roll/scale are free, the pose, noted in the scale history) against the
  // designation: the coarse anchor around q.coarsePosition, then the foveal one. With
  // q.requireAnchor nothing is refreshed unless an anchor confirms the position (std::nullopt;
  // (s, r) may still have moved).
  std::optional<Refreshed> refresh(const GrayView& img, const RefreshRequest& q, double& s,
                                   double& r);

  // A tracking cycle began / the designation made the templates.
  void countCycle() { ++cyclesSinceRefresh_; }
  void restart() { cyclesSinceRefresh_ = 0; }
  [[nodiscard]] long cyclesSinceRefresh() const { return cyclesSinceRefresh_; }

 private:
  const TrackerOptions& options_;
  TemplateLevels& levels_;
  LevelSearch& search_;
  PoseRefiner& poses_;
  ScaleHistory& scales_;
  long cyclesSinceRefresh_ = 0;
};

}  // namespace vsr::detail
