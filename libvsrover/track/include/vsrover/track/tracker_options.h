// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Options of the sign-correlation tracker (vsrSignCorrelationTracker) and its two presets.
///
/// Two presets:
/// - TrackerOptions::paper(): the 1997 Marsokhod tracker. One 32x32 template on the 128x120
///   sign image, peak over the whole image every cycle, template refreshed every N = 5 cycles by
///   cutting it at the tracked position, target lost after K below-threshold correlations; no
///   prediction, roll, scale, foveal level or anchoring.
/// - TrackerOptions{} (the default): the paper's correlator plus what the paper named as future
///   work. Search in a window around a predicted position (constant image velocity + motion
///   hints) with whole-image fallback; templates rebuilt for the estimated roll and scale (a
///   bank of rotated/scaled templates searched when the score decays, or roll/range hints from
///   the chassis and stereo); a full-resolution foveal template around the fixation point for
///   sub-pixel precision while the feature is small; refresh on score decay or scale/roll change,
///   with the new template's position measured against the original designation (anchored), so
///   that small errors are not integrated.
///
/// YAML mapping: vsrover/track/tracker_yaml.h.
#pragma once

#include <optional>
#include <string>

#include "vsrover/core/geometry.h"
#include "vsrover/correlate/match.h"
#include "vsrover/correlate/texture.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr {

/// When the tracking template is replaced by one cut from the current image.
enum class RefreshPolicy {
  kEveryN,    ///< Every N cycles (the paper: N = 5, ~15 cm of travel).
  kAdaptive,  ///< When the score decays or the estimated scale or roll moved away from the
              ///< template's.
  kNever,     ///< Keep the designation template (rebuilt for roll and scale only).
};

/// "every_n", "adaptive" or "never"; parseRefreshPolicy() throws vsr::InvalidArgument.
std::string refreshPolicyName(RefreshPolicy p);
RefreshPolicy parseRefreshPolicy(const std::string& name);

/// Expanding search pattern used after the target is lost (the paper: "stop, expanding search
/// pattern"): a square spiral of gaze offsets around where the target was last seen, exposed
/// to the control layer, which points the pan-tilt at it
/// (vsrSignCorrelationTracker::getSearchTarget()).
struct SearchPatternOptions {
  /// Spacing of the pattern's points, as a fraction of the image width (horizontal) and height
  /// (vertical). Default 0.5: neighbouring views overlap by half a field of view.
  double step = 0.5;
  /// Number of square rings around the centre (ring r has 8r points). Default 3 (49 points).
  int rings = 3;
  /// Cycles spent at each point before moving to the next. Default 4 (the head settles, then
  /// the whole-image search gets a few frames).
  int dwellCycles = 4;

  /// Throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Everything the tracker can be tuned with. Defaults are the improved tracker; see paper() for
/// the 1997 one. Sizes of the coarse level are in sign-image pixels (the subsampled image),
/// those of the foveal level in full-resolution pixels.
struct TrackerOptions {
  /// Coarse level: subsampling, DoG windows, weak threshold (the paper: 128x120, 10/14).
  FrontEndOptions frontEnd;
  /// Coarse template size, sign-image pixels. Default 32x32 (the paper's).
  Size templateSize{32, 32};
  /// Texture a designated patch must have (refused otherwise, with the reason).
  TextureOptions texture;
  /// Sub-pixel refinement of correlation peaks. Default equiangular.
  SubpixelMethod subpixel = SubpixelMethod::kEquiangular;

  /// Peak acceptance: which correlations count as a sighting of the target.
  struct Accept {
    /// The operator's "minimum correlation threshold": normalised score (0.5 = unrelated
    /// patterns, 1 = perfect) below which a correlation in the search window is a miss.
    /// Default 0.65: the best of the ~170 positions of a window over unrelated terrain scores
    /// 0.55-0.65 with 10/14 DoG signs (neighbouring bits are correlated, so the spread is wider
    /// than that of independent bits).
    double minScore = 0.65;
    /// Score below which an accepted sighting leaves the tracker in the weak state (and is not
    /// used to refresh the template unless the designation confirms it). Default 0.72.
    double weakScore = 0.72;
    /// Ambiguity: a whole-image peak whose second peak scores above maxRatio * best is rejected
    /// (a false positive is worse than a miss). 1 disables the test. Default 0.93.
    double maxRatio = 0.93;
    /// Score needed when many hypotheses were tried: a whole-image peak (fallback search and
    /// re-acquisition after loss) or a roll/scale bank searched after a miss. Default 0.76: the
    /// best whole-image peak of a template over unrelated terrain scores 0.60-0.72.
    double reacquireScore = 0.76;
    /// Consistency with the prediction: a fallback whole-image peak further than this from the
    /// predicted position (full-resolution pixels) is rejected while tracking; 0: no limit (the
    /// reacquireScore and maxRatio tests still apply). Default 0.
    double maxJump = 0.0;
    /// Consistency with the prediction inside the search window: a local peak within 1.5
    /// pixels of the predicted position is kept unless a farther one scores higher by more than
    /// this (normalised score), so periodic texture (bricks, furrows) and look-alikes do not make
    /// the track jump by a period. 0 disables. Default 0.03.
    double preferNearMargin = 0.03;
    void validate() const;
  } accept;

  /// Where to search.
  struct Search {
    /// Predict the next position from a constant image velocity (plus motion hints). Default true.
    bool predict = true;
    /// Weight of the newest displacement in the velocity estimate (0..1). Default 0.7.
    double velocitySmoothing = 0.7;
    /// Largest radius and growPerMiss (sign-image pixels): wider than any sign image the
    /// front end makes; the window is cut to the image anyway.
    static constexpr int kMaxSearchRadius = 4096;
    /// Half-size of the search window around the prediction, coarse sign-image pixels; 0 searches
    /// the whole image every cycle (the paper). Default 6 (30x24 full-resolution pixels at 5x4).
    int radius = 6;
    /// Added to the radius per consecutive miss (0 .. kMaxSearchRadius). Default 4.
    int growPerMiss = 4;
    /// After a miss in the window, search the whole image in the same cycle. Default true.
    bool wholeImageFallback = true;
    /// The roll/scale bank is searched when the coarse score falls below this fraction of its
    /// value one cycle after the last refresh (or on a miss). Default 0.9: an 8 deg roll jolt
    /// costs a 32x32 template about 0.1.
    double bankDecay = 0.9;
    void validate() const;
  } search;

  /// Template refresh.
  struct Refresh {
    /// Default kAdaptive (paper: kEveryN).
    RefreshPolicy policy = RefreshPolicy::kAdaptive;
    /// kEveryN: cycles between refreshes. Default 5 (the paper's).
    int everyN = 5;
    /// kAdaptive: refresh when the score falls below scoreDecay * the score the template had one
    /// cycle after it was made. Default 0.85.
    double scoreDecay = 0.85;
    /// kAdaptive: refresh when the estimated scale differs from the template's by this fraction.
    /// Default 0.10.
    double scaleChange = 0.10;
    /// kAdaptive: refresh when the estimated roll differs from the template's by this (deg).
    /// Default 4.
    double rollChangeDeg = 4.0;
    /// Measure the new template's position against the original designation (rebuilt at the
    /// current scale and roll) instead of trusting the tracked position: errors do not
    /// accumulate from refresh to refresh. Default true (paper: false).
    bool anchored = true;
    /// Normalised score the designation template must reach for its position to be used.
    /// Default 0.70.
    double anchorMinScore = 0.70;
    /// Largest correction an anchor measurement may make, coarse sign-image pixels. Default 2.
    double anchorMaxShift = 2.0;
    /// Texture (TextureReport::strongFraction) the designation template, resampled for the
    /// current pose, needs for its peak to be used. Lower than the designation requirement: a
    /// magnified patch has weaker DoG values, and the score test still applies. Default 0.3.
    double anchorMinStrongFraction = 0.3;
    /// Fraction of the anchor's correction applied (1: move to the anchor's position; less
    /// averages the anchor's own noise over successive refreshes while still bounding the
    /// drift: an error left by the template chain shrinks by 1 - anchorWeight per refresh).
    /// The designation, magnified 3-4 times late in an approach, peaks a few tenths of its own
    /// pixels off on smooth or periodic features, which a full correction copies into the track.
    /// Default 0.6 (1 before: 93.9 % of 1380 goal-set sequences tracked to the end, 95.7 % at
    /// 0.6; docs/tracker.md).
    double anchorWeight = 0.6;
    void validate() const;
  } refresh;

  /// Roll (the paper's main failure: 2 deg of chassis roll broke correlation).
  struct Roll {
    /// Rebuild templates for the estimated roll; search a bank of rolls when the score decays.
    /// Default true.
    bool enabled = true;
    /// Bank half-range, degrees (templates at -range .. +range around the estimate). Default 10.
    double rangeDeg = 10.0;
    /// Bank step, degrees (the best one is then refined by +-step/2 and a parabola). Default 5.
    double stepDeg = 5.0;
    void validate() const;
  } roll;

  /// Scale (the feature grows as the rover approaches).
  struct Scale {
    /// Rebuild templates for the estimated scale; search scale * step^(-1, 0, 1) when the
    /// score decays; predict a constant scale rate. Default true.
    bool enabled = true;
    /// Ratio between the scales tried. Default 1.06.
    double step = 1.06;
    /// Estimated magnification is kept in [minScale, maxScale] (relative to the designation).
    /// Defaults 0.5 and 16.
    double minScale = 0.5;
    double maxScale = 16.0;
    void validate() const;
  } scale;

  /// Foveal level: a full-resolution template in a window around the fixation point (the
  /// paper's "foveal high-resolution processing" and "hybrid high/low resolution templates").
  /// The coarse level finds the target; the foveal level gives its position to a fraction of a
  /// full-resolution pixel while it passes its own acceptance, and the coarse result is used
  /// when it does not (feature near, blurred, or foveal patch without texture).
  struct Foveal {
    /// Default true (paper: false).
    bool enabled = true;
    /// Template size, full-resolution pixels. Default 32x32.
    Size templateSize{32, 32};
    /// DoG windows, full-resolution pixels. Default 6/10.
    DogOptions dog{6, 10};
    /// Weak threshold, grey levels. Default 1.5.
    double weakThreshold = 1.5;
    /// Texture the foveal patch needs (TextureReport::strongFraction); below it the foveal level
    /// tries a coarser resolution, then stays off. Lower than the coarse level's requirement:
    /// the coarse level vets every foveal result. Default 0.35.
    double minStrongFraction = 0.35;
    /// Largest radius: the coarse result is within maxDisagreement coarse pixels, a few
    /// full-resolution pixels, of the foveal one; the window is (template + 2 radius)^2 pixels.
    static constexpr int kMaxRadius = 64;
    /// Half-size of the foveal search window around the coarse result, full-resolution pixels
    /// (1 .. kMaxRadius). Default 5.
    int radius = 5;
    /// Largest distance between the foveal and the coarse result, in coarse sign-image pixels
    /// (a larger one is a foveal false positive). Default 1.5.
    double maxDisagreement = 1.5;
    /// The foveal anchor (the designation's full-resolution patch) is used only while it is
    /// magnified at most this much: beyond it the patch is too small to be resampled sharply.
    /// Default 2.
    double anchorMaxScale = 2.0;
    /// Resolution follows the feature: at designation the finest foveal resolution at which the
    /// patch has texture is chosen (1, 1.5, 2.25 ... camera pixels per pixel, below the coarse
    /// level's), and as the feature grows the foveal pixel grows with it (refreshes), so the
    /// window keeps its footprint on the feature and the designation stays usable as an anchor.
    /// false: full resolution only. Default true.
    bool followScale = true;
    void validate() const;
  } foveal;

  /// Target loss (the paper: after a series of below-threshold correlations, stop and search).
  struct Loss {
    /// Consecutive misses after which the target is lost. Default 3.
    int lossCount = 3;
    SearchPatternOptions pattern;
    void validate() const;
  } loss;

  /// The 1997 tracker (see the file comment).
  static TrackerOptions paper();
  /// A preset by name: "paper" or "default". \throws vsr::InvalidArgument naming the text.
  static TrackerOptions preset(const std::string& name);

  /// Throws vsr::InvalidArgument naming the bad field and its allowed range.
  void validate() const;
};

}  // namespace vsr
