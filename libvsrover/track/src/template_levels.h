// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: the tracker's two correlation levels (the coarse one, on the subsampled
// image, and the foveal one, on a finer window around the fixation point) and the cache of their
// templates, rebuilt for the current roll and scale from stored grey patches.
#pragma once

#include <limits>

#include "patch_sampler.h"

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/core/numbers.h"
#include "vsrover/correlate/sign_template.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover/signal/sign_image.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::detail {

// One correlation level (coarse = subsampled image, foveal = window at a finer resolution).
struct Level {
  bool active = false;
  LevelGeometry geom;
  SignFrontEnd frontEnd{FrontEndOptions{}};
  SignImage signs;  // coarse: whole image of the current cycle; foveal: last window
  SignImage like;   // a sign image of this level, to make templates
  Rect window;      // foveal: camera rectangle of `signs`

  // Current template source (the image a refresh took it from) and the pose it had there.
  PatchSource source;
  Point2d sourceCentre;
  double sourceScale = 1.0;
  double sourceRoll = 0.0;
  // The template, built for (builtScale, builtRoll) from `source`.
  SignTemplate templ;
  double builtScale = kNaN;
  double builtRoll = kNaN;
  // Anchor template (from the designation patch), cached by pose.
  SignTemplate anchor;
  double anchorScale = kNaN;
  double anchorRoll = kNaN;
  // Score one cycle after the last refresh (decay reference); NaN until measured.
  double refScore = kNaN;
};

// Both levels, the designation patch their anchor templates come from, and the template cache.
// Holds a reference to the tracker's options, which must outlive it.
class TemplateLevels {
 public:
  explicit TemplateLevels(const TrackerOptions& options) : options_(options) {}
  TemplateLevels(const TemplateLevels&) = delete;
  TemplateLevels& operator=(const TemplateLevels&) = delete;

  Level coarse;
  Level foveal;
  PatchSource designation;  // full-resolution patch around the designated point
  Point2d designated;
  double fovealPixel = 1.0;   // camera pixels per foveal sign pixel now
  double fovealPixel0 = 1.0;  // ... at designation (scale 1)
  Size fovealCrop;            // camera size of every foveal window

  // Both levels afresh for images of size `image` (the foveal one at full resolution).
  void setUp(Size image);
  // The coarse sign image of the cycle's camera image.
  void processCoarse(const GrayView& img) { coarse.frontEnd.process(img, coarse.signs); }

  // Largest foveal pixel: the foveal level stays finer than the coarse one.
  [[nodiscard]] double maxFovealPixel() const;
  // The foveal level at `pixel` camera pixels per sign pixel: a fixed-size window (so every
  // window's sign image has the same resolution as the templates) area-averaged by `pixel`.
  void configureFoveal(double pixel);
  // The foveal pixel the feature's scale asks for (a constant footprint on the feature).
  [[nodiscard]] double wantedFovealPixel(double s) const;
  // Whether the designation patch can give a sharp foveal template at scale s: it must not be
  // magnified more than anchorMaxScale.
  [[nodiscard]] bool fovealAnchorUsable(double s) const;
  // Makes the foveal sign image of the window centred (as far as the image allows) on camera
  // point `c`. The window has a fixed size (configureFoveal()); false when it does not fit.
  bool prepareFoveal(const GrayView& img, Point2d c);

  // Camera pixels per coarse sign pixel along the coarser axis.
  [[nodiscard]] double coarsePixel() const;
  // Largest roll a template source must cover.
  [[nodiscard]] double maxRollDeg() const;

  // Captures the designation patch around `p`: enough for both levels at the smallest scale.
  void captureDesignation(const GrayView& img, Point2d p);
  // Captures a template source for `level` around camera point `c` of `img`, which has pose
  // (scale, roll) there; forgets the level's template and decay reference.
  void captureSource(Level& level, const GrayView& img, Point2d c, double scale, double roll);

  // The template of `level` at pose (scale, roll), from its source / from the designation.
  SignTemplate build(const Level& level, double scale, double roll);
  SignTemplate buildAnchor(const Level& level, double scale, double roll);
  // level.templ for pose (scale, roll), rebuilt only when the pose moved.
  void ensureTemplate(Level& level, double scale, double roll);
  // level.anchor for pose (scale, roll), rebuilt only when the pose moved.
  const SignTemplate& anchorTemplate(Level& level, double scale, double roll);

 private:
  const TrackerOptions& options_;
  BuildScratch scratch_;
  GrayImage sourceScratch_;
};

}  // namespace vsr::detail
