// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: the state of a vsrSignCorrelationTracker and its cycle, made of the parts
// in the headers below (levels and templates, searches, pose refinement, refresh,
// re-acquisition).
#pragma once

#include <optional>

#include <visp3/core/vpCameraParameters.h>

#include "level_search.h"
#include "pose_refinement.h"
#include "reacquisition.h"
#include "scale_history.h"
#include "template_levels.h"
#include "template_refresh.h"

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/track/sign_correlation_tracker.h"
#include "vsrover/track/track_result.h"
#include "vsrover/track/tracker_options.h"

struct vsrSignCorrelationTracker::Impl {
  vsr::TrackerOptions options;
  std::optional<vpCameraParameters> cam;
  std::optional<double> depth;
  std::optional<double> referenceDepth;  // depth at scale 1
  std::optional<double> rollHint;
  std::optional<double> scaleHint;
  bool scaleHinted = false;  // the last cycle used a scale hint
  vsr::Point2d motionHint;

  bool initialised = false;
  vsr::Size imageSize;
  vsr::detail::TemplateLevels levels{options};
  vsr::detail::LevelSearch search{options, levels};
  vsr::detail::PoseRefiner poses{options, levels, search};
  vsr::detail::ScaleHistory scales;
  vsr::detail::TemplateRefresh refresher{options, levels, search, poses, scales};
  vsr::detail::Reacquisition reacquisition{options, levels, search, refresher};

  vsr::TrackResult result;
  vsr::DesignationReport report;
  vsr::Point2d velocity;

  // \throws vsr::InvalidArgument when `o` does not validate.
  explicit Impl(const vsr::TrackerOptions& o);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Designates the feature at `p` of `img` (tracker_designation.cpp).
  void designate(const vsr::GrayView& img, vsr::Point2d p);
  // One cycle on `img`: predicts, then tracks or searches after loss (tracker_cycle.cpp).
  vsr::TrackResult cycle(const vsr::GrayView& img);
  // Where the control layer should look (getSearchTarget()).
  [[nodiscard]] vsr::Point2d searchTarget() const;

 private:
  // The pose axes the tracker estimates itself this cycle.
  [[nodiscard]] vsr::detail::PoseFreedom freedom() const;
  // The scale predicted from `prev`; a scale hint that takes over from the tracker's own
  // estimate relabels the template sources.
  double predictScale(const vsr::TrackResult& prev, bool lostBefore);

  // What one tracking cycle works on: the prediction, the pose and the levels' sightings.
  struct Work {
    vsr::Point2d pred;
    double s = 1.0;
    double r = 0.0;
    int radius = 0;
    vsr::detail::Sighting coarse;
    bool coarseOk = false;
    vsr::detail::Sighting foveal;
    bool fovealOk = false;
    [[nodiscard]] bool seen() const { return coarseOk || fovealOk; }
  };
  // A cycle while the target is held: the steps below in order.
  vsr::TrackResult trackCycle(const vsr::GrayView& img, const vsr::TrackResult& prev, Work& w,
                              vsr::Point2d hint);
  // The coarse level: the prediction window, the pose bank on a decay, pose probes on a mild
  // one, the whole image when the window missed.
  void searchCoarseLevel(Work& w, const vsr::TrackResult& prev, vsr::TrackResult& out);
  // The foveal level around the coarse sighting (or the prediction when there is none).
  void searchFovealLevel(const vsr::GrayView& img, Work& w);
  // The cycle's position, level, score and state from the sightings (or the miss count).
  void classify(const Work& w, const vsr::TrackResult& prev, vsr::TrackResult& out) const;
  // The refresh policy (decideRefresh()) and, when it says so, the refresh.
  void refreshIfDue(const vsr::GrayView& img, const Work& w, vsr::TrackResult& out);
};
