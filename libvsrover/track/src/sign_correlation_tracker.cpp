// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/sign_correlation_tracker.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpTrackingException.h>

#include "patch_sampler.h"

#include "vsrover/core/error.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/signal/adapt_visp.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover/signal/subsample.h"
#include "vsrover/track/search_pattern.h"

namespace {

using vsr::Point2d;
using vsr::Rect;
using vsr::Size;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kWhole = -1;  // search radius meaning "the whole image"
// Score margins (fractions of the template's bits) by which a pose probe must beat the current
// pose in the refinement on a mild decay. A roll probe needs more: roll changes few bits of a
// template of a smooth or blob-like feature, and 4 bits in 1000 let noise walk the roll estimate
// by degrees (vsr-track-eval, goal sets over seeds 1-8: 95.0 % with 16 in 1000, 93.5 % with 4).
constexpr double kScaleProbeNoise = 0.004;
constexpr double kRollProbeNoise = 0.016;
// Foveal sign pixels within which two position estimates (tracked, coarse anchor, foveal
// anchor) agree: about the foveal peak's spread on the sequences of vsr-track-eval.
constexpr double kAnchorAgreement = 1.5;

double dist(Point2d a, Point2d b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Vertex of the parabola through (-1, a), (0, b), (1, c), clamped to [-1, 1].
double parabolaVertex(double a, double b, double c) {
  const double d = a - 2.0 * b + c;
  if (d >= 0.0) return 0.0;
  return std::clamp(0.5 * (a - c) / d, -1.0, 1.0);
}

// A correlation result in camera coordinates.
struct Sighting {
  bool searched = false;
  Point2d pos;
  double score = 0.0;
  double ratio = 0.0;
  bool whole = false;
};

// One correlation level (coarse = subsampled image, foveal = full-resolution window).
struct Level {
  bool active = false;
  vsr::detail::LevelGeometry geom;
  vsr::SignFrontEnd frontEnd{vsr::FrontEndOptions{}};
  vsr::SignImage signs;  // coarse: whole image of the current cycle; foveal: last window
  vsr::SignImage like;   // a sign image of this level, to make templates
  Rect window;           // foveal: camera rectangle of `signs`

  // Current template source (the image a refresh took it from) and the pose it had there.
  vsr::detail::PatchSource source;
  Point2d sourceCentre;
  double sourceScale = 1.0;
  double sourceRoll = 0.0;
  // The template, built for (builtScale, builtRoll) from `source`.
  vsr::SignTemplate templ;
  double builtScale = kNaN;
  double builtRoll = kNaN;
  // Anchor template (from the designation patch), cached by pose.
  vsr::SignTemplate anchor;
  double anchorScale = kNaN;
  double anchorRoll = kNaN;
  // Score one cycle after the last refresh (decay reference); NaN until measured.
  double refScore = kNaN;
};

}  // namespace

struct vsrSignCorrelationTracker::Impl {
  vsr::TrackerOptions options;
  std::optional<vpCameraParameters> cam;
  std::optional<double> depth;
  std::optional<double> referenceDepth;  // depth at scale 1
  std::optional<double> rollHint;
  std::optional<double> scaleHint;
  bool scaleHinted = false;  // the last cycle used a scale hint
  Point2d motionHint;

  bool initialised = false;
  Size imageSize;
  Level coarse;
  Level foveal;
  vsr::detail::PatchSource designation;  // full-resolution patch around the designated point
  double fovealPixel = 1.0;              // camera pixels per foveal sign pixel now
  double fovealPixel0 = 1.0;             // ... at designation (scale 1)
  Size fovealCrop;                       // camera size of every foveal window
  Point2d designated;
  vsr::detail::BuildScratch scratch;
  vsr::GrayImage sourceScratch;
  vsr::Correlator correlator;

  vsr::TrackResult result;
  vsr::DesignationReport report;
  Point2d velocity;
  double scaleRate = 1.0;
  // Last scale measured against the designation (anchor) or a bank, and its cycle.
  double measuredScale = 1.0;
  long measuredCycle = 0;
  std::deque<std::pair<long, double>> scaleHistory;  // (cycle, log scale) measurements
  long cyclesSinceRefresh = 0;
  long searchCycles = 0;
  Point2d lastSeen;
  vsr::SearchPattern pattern;

  explicit Impl(const vsr::TrackerOptions& o) : options(o), pattern(o.loss.pattern) {
    options.validate();
  }

  // ---- levels -------------------------------------------------------------------------------

  void setUpLevels(Size image) {
    coarse = Level{};
    coarse.active = true;
    coarse.frontEnd = vsr::SignFrontEnd(options.frontEnd);
    options.frontEnd.validateFor(image);
    const Size work = options.frontEnd.subsample.value_or(image);
    coarse.geom.pixelX = static_cast<double>(image.width) / work.width;
    coarse.geom.pixelY = static_cast<double>(image.height) / work.height;
    coarse.geom.dog = options.frontEnd.dog;
    coarse.geom.weakThreshold = options.frontEnd.weakThreshold;
    coarse.geom.templateSize = options.templateSize;

    foveal = Level{};
    foveal.active = options.foveal.enabled;
    foveal.geom.dog = options.foveal.dog;
    foveal.geom.weakThreshold = options.foveal.weakThreshold;
    foveal.geom.templateSize = options.foveal.templateSize;
    configureFoveal(1.0);
  }

  // Largest foveal pixel: the foveal level stays finer than the coarse one.
  [[nodiscard]] double maxFovealPixel() const {
    return std::max(1.0, std::min(coarse.geom.pixelX, coarse.geom.pixelY) / 1.25);
  }

  // The foveal level at `pixel` camera pixels per sign pixel: a fixed-size window (so every
  // window's sign image has the same resolution as the templates) area-averaged by `pixel`.
  void configureFoveal(double pixel) {
    const Size t = foveal.geom.templateSize;
    const int m = foveal.geom.dog.outer / 2 + 1;
    const int reach = 2 * options.foveal.radius;  // the widest foveal search
    const Size work{t.width + 2 * reach + 2 * m + 1, t.height + 2 * reach + 2 * m + 1};
    vsr::FrontEndOptions fo;
    fo.dog = options.foveal.dog;
    fo.weakThreshold = options.foveal.weakThreshold;
    fo.weakMask = true;
    if (pixel <= 1.0 + 1e-9) {
      fovealPixel = 1.0;
      fovealCrop = work;
      fo.subsample = std::nullopt;
    } else {
      fovealPixel = pixel;
      fovealCrop = Size{static_cast<int>(std::lround(work.width * pixel)),
                        static_cast<int>(std::lround(work.height * pixel))};
      fo.subsample = work;
    }
    foveal.frontEnd = vsr::SignFrontEnd(fo);
    foveal.geom.pixelX = static_cast<double>(fovealCrop.width) / work.width;
    foveal.geom.pixelY = static_cast<double>(fovealCrop.height) / work.height;
    foveal.builtScale = kNaN;
    foveal.anchorScale = kNaN;
    // A sign image of this level's resolution, to make templates before the first window.
    foveal.like =
        vsr::SignImage(work, true, vsr::SignImageInfo{fovealCrop, fo.dog, fo.weakThreshold});
  }

  [[nodiscard]] double maxRollDeg() const {
    return options.roll.enabled ? options.roll.rangeDeg + options.roll.stepDeg + 2.0 : 2.0;
  }

  // Captures a template source for `level` around camera point `c` of `img`.
  void captureSource(Level& level, const vsr::GrayView& img, Point2d c, double scale, double roll) {
    const Point2d h = vsr::detail::sourceHalfExtent(level.geom, 0.7, maxRollDeg());
    const vsr::GrayImage& sub = level.frontEnd.subsampled();
    if (&level == &coarse && !sub.empty()) {
      // The coarse level's own subsampled image: templates near the capture pose are then
      // bilinear samples of it (fast), and it holds what the coarse level sees.
      const double px = level.geom.pixelX;
      const double py = level.geom.pixelY;
      const int x0 = static_cast<int>(std::floor((c.x - h.x) / px));
      const int y0 = static_cast<int>(std::floor((c.y - h.y) / py));
      const int x1 = static_cast<int>(std::ceil((c.x + h.x) / px));
      const int y1 = static_cast<int>(std::ceil((c.y + h.y) / py));
      level.source.capture(vsr::view(sub), Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1}, px, py);
    } else {
      const int x0 = static_cast<int>(std::floor(c.x - h.x));
      const int y0 = static_cast<int>(std::floor(c.y - h.y));
      const int x1 = static_cast<int>(std::ceil(c.x + h.x));
      const int y1 = static_cast<int>(std::ceil(c.y + h.y));
      const Rect r =
          Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1}.intersect(Rect{0, 0, img.width(), img.height()});
      const double px = level.geom.pixelX;
      const double py = level.geom.pixelY;
      if ((px > 1.01 || py > 1.01) && !r.empty()) {
        // Area-average the rectangle to the level's resolution first: templates near the capture
        // pose are then bilinear samples of it.
        const Size small{std::max(1, static_cast<int>(std::lround(r.width / px))),
                         std::max(1, static_cast<int>(std::lround(r.height / py)))};
        vsr::subsampleArea(img.crop(r), small, sourceScratch);
        level.source.capture(vsr::view(sourceScratch), Rect{0, 0, small.width, small.height},
                             static_cast<double>(r.width) / small.width,
                             static_cast<double>(r.height) / small.height, r.x, r.y);
      } else {
        level.source.capture(img, Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1});
      }
    }
    level.sourceCentre = c;
    level.sourceScale = scale;
    level.sourceRoll = roll;
    level.builtScale = kNaN;
    level.builtRoll = kNaN;
    level.refScore = kNaN;
  }

  // Poses closer than this share a template (0.8% of scale moves the template's edge by 0.13
  // pixels; 0.3 deg moves its corner by 0.12).
  static bool samePose(double s0, double r0, double s1, double r1) {
    return std::isfinite(s0) && std::abs(std::log(s1 / s0)) < 0.008 && std::abs(r1 - r0) < 0.3;
  }

  vsr::SignTemplate build(const Level& level, double scale, double roll) {
    return vsr::detail::buildTemplate(level.source, level.sourceCentre, scale / level.sourceScale,
                                      roll - level.sourceRoll, level.geom, level.like, scratch);
  }

  vsr::SignTemplate buildAnchor(const Level& level, double scale, double roll) {
    return vsr::detail::buildTemplate(designation, designated, scale, roll, level.geom, level.like,
                                      scratch);
  }

  void ensureTemplate(Level& level, double scale, double roll) {
    if (samePose(level.builtScale, level.builtRoll, scale, roll)) return;
    level.templ = build(level, scale, roll);
    level.builtScale = scale;
    level.builtRoll = roll;
  }

  const vsr::SignTemplate& anchorTemplate(Level& level, double scale, double roll) {
    if (!samePose(level.anchorScale, level.anchorRoll, scale, roll)) {
      level.anchor = buildAnchor(level, scale, roll);
      level.anchorScale = scale;
      level.anchorRoll = roll;
    }
    return level.anchor;
  }

  // ---- searches -----------------------------------------------------------------------------

  vsr::SearchOptions searchOptions(std::optional<Rect> window) const {
    vsr::SearchOptions so;
    so.window = window;
    so.subpixel = options.subpixel;
    return so;
  }

  // Searches `t` in the coarse sign image around camera point `c` (radius in sign pixels, or
  // kWhole).
  // Sub-pixel offset of a peak from its two neighbours (the correlator's methods).
  [[nodiscard]] double subpixel(double left, double centre, double right) const {
    switch (options.subpixel) {
      case vsr::SubpixelMethod::kNone: return 0.0;
      case vsr::SubpixelMethod::kParabola: {
        const double d = left - 2.0 * centre + right;
        return d < 0.0 ? 0.5 * (left - right) / d : 0.0;
      }
      case vsr::SubpixelMethod::kEquiangular: {
        const double rise = right >= left ? centre - left : centre - right;
        return rise > 0.0 ? 0.5 * (right - left) / rise : 0.0;
      }
    }
    return 0.0;
  }

  // Consistency with the prediction: when the window's best peak lies away from the predicted
  // anchor position `q` but a local maximum within 1.5 pixels of it scores almost as well
  // (periodic texture, look-alikes), the near one is kept. Works on the last search's surface.
  void preferNear(vsr::Match& m, Point2d q) const {
    const double margin = options.accept.preferNearMargin;
    if (margin <= 0.0) return;
    const vsr::CorrelationSurface& sf = correlator.surface();
    const Rect a = sf.anchors;
    if (std::max(std::abs(m.best.x - q.x), std::abs(m.best.y - q.y)) <= 1.5) return;
    int bx = 0;
    int by = 0;
    int bs = -1;
    for (int y = static_cast<int>(std::ceil(q.y - 1.5));
         y <= static_cast<int>(std::floor(q.y + 1.5)); ++y) {
      for (int x = static_cast<int>(std::ceil(q.x - 1.5));
           x <= static_cast<int>(std::floor(q.x + 1.5)); ++x) {
        if (!a.contains(x, y)) continue;
        const int v = sf.at(x, y);
        if (v > bs) {
          bs = v;
          bx = x;
          by = y;
        }
      }
    }
    if (bs < 0 || m.best.score - bs >= margin * m.maxScore) return;
    // It must be a peak, not the slope of the far one.
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx != 0 || dy != 0) && a.contains(bx + dx, by + dy) && sf.at(bx + dx, by + dy) > bs)
          return;
      }
    }
    m.best = vsr::Peak{bx, by, bs};
    m.position = Point2d{static_cast<double>(bx), static_cast<double>(by)};
    if (a.contains(bx - 1, by) && a.contains(bx + 1, by)) {
      m.position.x += subpixel(sf.at(bx - 1, by), bs, sf.at(bx + 1, by));
    }
    if (a.contains(bx, by - 1) && a.contains(bx, by + 1)) {
      m.position.y += subpixel(sf.at(bx, by - 1), bs, sf.at(bx, by + 1));
    }
  }

  Sighting searchCoarse(const vsr::SignTemplate& t, Point2d c, int radius) {
    Sighting s;
    const vsr::SignImage& img = coarse.signs;
    const Rect valid = vsr::Correlator::validAnchors(t, img);
    std::optional<Rect> window;
    if (radius != kWhole) {
      const Point2d q = img.fromSource(c);
      const int qx = static_cast<int>(std::lround(q.x));
      const int qy = static_cast<int>(std::lround(q.y));
      const Rect w =
          Rect{qx - radius, qy - radius, 2 * radius + 1, 2 * radius + 1}.intersect(valid);
      if (w.empty()) return s;
      window = w;
    }
    vsr::Match m = correlator.search(t, img, searchOptions(window));
    if (radius != kWhole && radius > 1) preferNear(m, img.fromSource(c));
    s.searched = true;
    s.pos = img.toSource(m.position);
    s.score = m.normalizedScore();
    s.ratio = m.ratio();
    s.whole = radius == kWhole;
    return s;
  }

  // Makes the foveal sign image of the window centred (as far as the image allows) on camera
  // point `c`. The window has a fixed size (configureFoveal()).
  bool prepareFoveal(const vsr::GrayView& img, Point2d c, int /*radius*/) {
    if (fovealCrop.width > img.width() || fovealCrop.height > img.height()) return false;
    const int x0 = std::clamp(static_cast<int>(std::lround(c.x - 0.5 * fovealCrop.width)), 0,
                              img.width() - fovealCrop.width);
    const int y0 = std::clamp(static_cast<int>(std::lround(c.y - 0.5 * fovealCrop.height)), 0,
                              img.height() - fovealCrop.height);
    const Rect r{x0, y0, fovealCrop.width, fovealCrop.height};
    foveal.frontEnd.process(img.crop(r), foveal.signs);
    foveal.window = r;
    return true;
  }

  Sighting searchFoveal(const vsr::SignTemplate& t, Point2d c, int radius) {
    Sighting s;
    const vsr::SignImage& img = foveal.signs;
    const Rect valid = vsr::Correlator::validAnchors(t, img);
    const Point2d q = img.fromSource({c.x - foveal.window.x, c.y - foveal.window.y});
    const int qx = static_cast<int>(std::lround(q.x));
    const int qy = static_cast<int>(std::lround(q.y));
    const Rect w = Rect{qx - radius, qy - radius, 2 * radius + 1, 2 * radius + 1}.intersect(valid);
    if (w.empty()) return s;
    vsr::Match m = correlator.search(t, img, searchOptions(w));
    if (radius > 1) preferNear(m, q);
    s.searched = true;
    const Point2d p = img.toSource(m.position);
    s.pos = Point2d{p.x + foveal.window.x, p.y + foveal.window.y};
    s.score = m.normalizedScore();
    s.ratio = m.ratio();
    return s;
  }

  // Whether the designation patch can give a sharp foveal template at scale s: it must not be
  // magnified more than anchorMaxScale.
  [[nodiscard]] bool fovealAnchorUsable(double s) const {
    return fovealPixel / s >= 1.0 / options.foveal.anchorMaxScale - 1e-9;
  }

  // The foveal pixel the feature's scale asks for (a constant footprint on the feature).
  [[nodiscard]] double wantedFovealPixel(double s) const {
    if (!options.foveal.followScale) return fovealPixel;
    return std::clamp(fovealPixel0 * s, 1.0, maxFovealPixel());
  }

  [[nodiscard]] bool acceptNormal(const Sighting& s) const {
    return s.searched && s.score >= options.accept.minScore;
  }
  [[nodiscard]] bool acceptStrict(const Sighting& s) const {
    return s.searched && s.score >= options.accept.reacquireScore &&
           s.ratio <= options.accept.maxRatio;
  }

  // Roll and scale bank around pose (s, r) on the coarse level: returns the best sighting and
  // updates (s, r). `c`, `radius`: where to search.
  Sighting bankSearch(const vsr::GrayView& /*img*/, Point2d c, int radius, double& s, double& r,
                      Sighting current) {
    const bool doRoll = options.roll.enabled && !rollHint && options.roll.rangeDeg > 0.0;
    const bool doScale = options.scale.enabled && !scaleHint;
    Sighting best = current;
    double bestS = s;
    double bestR = r;
    auto tryPose = [&](double ts, double tr) {
      const vsr::SignTemplate t = build(coarse, ts, tr);
      return searchCoarse(t, c, radius);
    };
    if (doRoll) {
      const double step = options.roll.stepDeg;
      const int n = static_cast<int>(std::floor(options.roll.rangeDeg / step + 1e-9));
      for (int k = -n; k <= n; ++k) {
        if (k == 0) continue;
        const Sighting t = tryPose(s, r + k * step);
        if (t.score > best.score) {
          best = t;
          bestR = r + k * step;
        }
      }
      // Refine by half a step on each side and a parabola.
      const double h = 0.5 * step;
      const Sighting lo = tryPose(s, bestR - h);
      const Sighting hi = tryPose(s, bestR + h);
      const double v = parabolaVertex(lo.score, best.score, hi.score);
      if (lo.score > best.score) {
        best = lo;
        bestR -= h;
      } else if (hi.score > best.score) {
        best = hi;
        bestR += h;
      } else if (std::abs(v) > 0.05) {
        const double rr = bestR + v * h;
        const Sighting t = tryPose(s, rr);
        if (t.score >= best.score) {
          best = t;
          bestR = rr;
        }
      }
    }
    if (doScale) {
      const double st = options.scale.step;
      const Sighting lo = tryPose(bestS / st, bestR);
      const Sighting hi = tryPose(bestS * st, bestR);
      const double v = parabolaVertex(lo.score, best.score, hi.score);
      if (lo.score > best.score || hi.score > best.score) {
        const bool up = hi.score > lo.score;
        best = up ? hi : lo;
        bestS = up ? bestS * st : bestS / st;
      } else if (std::abs(v) > 0.05) {
        const double ss = bestS * std::pow(st, v);
        const Sighting t = tryPose(ss, bestR);
        if (t.score >= best.score) {
          best = t;
          bestS = ss;
        }
      }
    }
    s = std::clamp(bestS, options.scale.minScale, options.scale.maxScale);
    r = bestR;
    return best;
  }

  // ---- designation --------------------------------------------------------------------------

  void designate(const vsr::GrayView& img, Point2d p) {
    initialised = false;
    if (!(std::isfinite(p.x) && std::isfinite(p.y)) || p.x < 0 || p.y < 0 ||
        p.x > img.width() - 1 || p.y > img.height() - 1) {
      throw vsr::SizeError("designated point (" + fmt(p.x) + ", " + fmt(p.y) + ") is outside the " +
                           vsr::toString(img.size()) + " image");
    }
    setUpLevels(img.size());
    imageSize = img.size();
    coarse.frontEnd.process(img, coarse.signs);
    coarse.like = coarse.signs;
    // The coarse template must fit in the sign image around the point.
    {
      const Point2d q = coarse.signs.fromSource(p);
      const vsr::Size t = options.templateSize;
      const Rect valid{t.width / 2, t.height / 2, coarse.signs.width() - t.width + 1,
                       coarse.signs.height() - t.height + 1};
      const int qx = static_cast<int>(std::lround(q.x));
      const int qy = static_cast<int>(std::lround(q.y));
      if (!valid.contains(qx, qy)) {
        const Point2d lo =
            coarse.signs.toSource({static_cast<double>(valid.x), static_cast<double>(valid.y)});
        const Point2d hi = coarse.signs.toSource(
            {static_cast<double>(valid.right() - 1), static_cast<double>(valid.bottom() - 1)});
        throw vsr::SizeError("designated point (" + fmt(p.x) + ", " + fmt(p.y) +
                             ") is too close to the border of the " + vsr::toString(img.size()) +
                             " image for a " + vsr::toString(t) + " template on the " +
                             vsr::toString(coarse.signs.size()) +
                             " sign image: designate inside x " + fmt(lo.x) + ".." + fmt(hi.x) +
                             ", y " + fmt(lo.y) + ".." + fmt(hi.y));
      }
    }
    designated = p;
    const double roll0 = rollHint.value_or(0.0);
    // Designation patch: enough for both levels at the smallest scale.
    {
      const Point2d h =
          vsr::detail::sourceHalfExtent(coarse.geom, options.scale.minScale, maxRollDeg());
      const int x0 = static_cast<int>(std::floor(p.x - h.x));
      const int y0 = static_cast<int>(std::floor(p.y - h.y));
      designation.capture(img, Rect{x0, y0, static_cast<int>(std::ceil(2 * h.x)) + 2,
                                    static_cast<int>(std::ceil(2 * h.y)) + 2});
    }
    captureSource(coarse, img, p, 1.0, roll0);
    ensureTemplate(coarse, 1.0, roll0);
    const vsr::TextureReport tex = coarse.templ.texture();
    const vsr::TextureVerdict verdict = vsr::assessTexture(tex, options.texture);
    if (!verdict.textured) {
      throw vsr::InvalidArgument("cannot designate (" + fmt(p.x) + ", " + fmt(p.y) +
                                 "): " + verdict.reason);
    }
    report = vsr::DesignationReport{};
    report.position = p;
    report.coarseStrongFraction = tex.strongFraction.value_or(1.0);
    report.coarseSignBalance = tex.signBalance;
    {
      const Sighting w = searchCoarse(coarse.templ, p, kWhole);
      report.ambiguity = w.ratio;
    }
    if (foveal.active) {
      // The finest foveal resolution at which the patch has texture (full resolution first; a
      // smooth feature gets a coarser foveal level, still finer than the coarse one).
      std::vector<double> pixels{1.0};
      if (options.foveal.followScale) {
        for (double px = 1.5; px < maxFovealPixel() * 1.05; px *= 1.5) {
          pixels.push_back(std::min(px, maxFovealPixel()));
        }
      }
      foveal.active = false;
      for (double px : pixels) {
        configureFoveal(px);
        if (!prepareFoveal(img, p, options.foveal.radius)) {
          report.fovealReason = "the foveal window does not fit in the image";
          break;
        }
        captureSource(foveal, img, p, 1.0, roll0);
        ensureTemplate(foveal, 1.0, roll0);
        vsr::TextureOptions ft = options.texture;
        ft.minStrongFraction = options.foveal.minStrongFraction;
        const vsr::TextureVerdict fv = vsr::assessTexture(foveal.templ.texture(), ft);
        if (fv.textured) {
          foveal.active = true;
          fovealPixel0 = px;
          report.fovealReason.clear();
          break;
        }
        report.fovealReason = "foveal patch: " + fv.reason;
      }
      report.fovealPixel = fovealPixel;
    } else {
      report.fovealReason = "disabled in the options";
    }
    report.fovealActive = foveal.active;

    if (depth) referenceDepth = depth;
    result = vsr::TrackResult{};
    result.state = vsr::TrackState::kTracking;
    result.position = p;
    result.score = 1.0;
    result.coarseScore = 1.0;
    result.level = foveal.active ? vsr::TrackLevel::kFoveal : vsr::TrackLevel::kCoarse;
    result.scale = 1.0;
    result.rollDeg = roll0;
    velocity = {};
    scaleRate = 1.0;
    measuredScale = 1.0;
    measuredCycle = 0;
    scaleHistory.clear();
    cyclesSinceRefresh = 0;
    searchCycles = 0;
    lastSeen = p;
    motionHint = {};
    scaleHinted = true;  // the designation's scale is exact: a first hint is not a takeover
    initialised = true;
  }

  // ---- refresh ------------------------------------------------------------------------------

  // A scale measured at `cycle` (anchor, bank or refinement): the scale rate used for the
  // prediction is the least-squares slope of log(scale) over the recent measurements, so that
  // one noisy measurement does not set the rate.
  void noteScale(double scale, long cycle) {
    if (!scaleHistory.empty() && scaleHistory.back().first == cycle) scaleHistory.pop_back();
    scaleHistory.emplace_back(cycle, std::log(scale));
    while (!scaleHistory.empty() &&
           (scaleHistory.front().first < cycle - 12 || scaleHistory.size() > 10)) {
      scaleHistory.pop_front();
    }
    measuredScale = scale;
    measuredCycle = cycle;
    if (scaleHistory.size() < 3 || scaleHistory.back().first - scaleHistory.front().first < 3) {
      return;
    }
    double n = 0.0;
    double sx = 0.0;
    double sy = 0.0;
    double sxx = 0.0;
    double sxy = 0.0;
    for (const auto& [c, ls] : scaleHistory) {
      const auto x = static_cast<double>(c);
      n += 1.0;
      sx += x;
      sy += ls;
      sxx += x * x;
      sxy += x * ls;
    }
    const double d = n * sxx - sx * sx;
    if (d <= 0.0) return;
    scaleRate = std::clamp(std::exp((n * sxy - sx * sy) / d), 0.9, 1.1);
  }

  // Refines (s, r) against the designation around camera point `c` of the coarse level: a
  // parabola through the anchor scores at s / step, s, s * step (and r -+ step / 2). Returns the
  // anchor sighting at the refined pose.
  Sighting refineAnchorPose(Point2d c, int rad, double& s, double& r, bool thoroughRoll) {
    Sighting a0 = searchCoarse(anchorTemplate(coarse, s, r), c, rad);
    if (!a0.searched) return a0;
    bool moved = false;
    if (options.scale.enabled && !scaleHint) {
      const double st = std::sqrt(options.scale.step);
      const Sighting lo = searchCoarse(buildAnchor(coarse, s / st, r), c, rad);
      const Sighting hi = searchCoarse(buildAnchor(coarse, s * st, r), c, rad);
      // A refinement, not a search (the bank searches): half steps, at most one of them.
      const double v = std::clamp(parabolaVertex(lo.score, a0.score, hi.score), -1.0, 1.0);
      s = std::clamp(s * std::pow(st, v), options.scale.minScale, options.scale.maxScale);
      moved = moved || std::abs(v) > 0.02;
    }
    // Roll is found by the bank search (when the score decays); here it is only refined, and
    // only when there is some (saves two template builds per refresh on level ground).
    // A roll the tracker only just noticed (the bank ran, or the roll moved since the last
    // template) is refined in up to three quarter-step moves against the designation.
    if (options.roll.enabled && !rollHint && std::abs(r) > 0.5) {
      const double h = 0.25 * options.roll.stepDeg;
      const int passes = thoroughRoll ? 3 : 1;
      for (int pass = 0; pass < passes; ++pass) {
        const Sighting lo = searchCoarse(buildAnchor(coarse, s, r - h), c, rad);
        const Sighting hi = searchCoarse(buildAnchor(coarse, s, r + h), c, rad);
        const Sighting mid = moved ? searchCoarse(anchorTemplate(coarse, s, r), c, rad) : a0;
        double v = 0.0;
        if (lo.score > mid.score && lo.score >= hi.score) {
          v = -1.0;
        } else if (hi.score > mid.score) {
          v = 1.0;
        } else {
          v = parabolaVertex(lo.score, mid.score, hi.score);
        }
        r += v * h;
        moved = moved || std::abs(v) > 0.02;
        if (std::abs(v) < 0.5) break;
      }
    }
    return moved ? searchCoarse(anchorTemplate(coarse, s, r), c, rad) : a0;
  }

  // Refreshes the templates from `img` at `pos` (pose s, r); with anchoring, first measures the
  // position (and, when roll/scale are on, the pose) against the designation. Returns the
  // (possibly corrected) position; with `requireAnchor`, nothing is refreshed unless the anchor
  // confirms the position (returns std::nullopt).
  // `fovealPosition`: `pos` is the foveal level's result. Unless a roll jolt was just found
  // (`thoroughRoll`), the foveal anchor is then searched around it, and the coarse anchor does
  // not move it while the foveal anchor is usable (sharp and textured): a coarse template of a
  // feature that is small in the image holds mostly the ground around and behind it, at other
  // depths, and as the rover approaches that parallax biases the coarse peaks (the coarse anchor,
  // rebuilt for the feature's scale, by up to its whole allowed shift) while the foveal window sits
  // on the feature itself.
  std::optional<Point2d> refresh(const vsr::GrayView& img, Point2d pos, Point2d coarsePos,
                                 bool fovealPosition, double& s, double& r, long cycleNumber,
                                 bool requireAnchor, bool& anchoredOut, bool thoroughRoll = false) {
    anchoredOut = false;
    Point2d at = pos;
    if (options.refresh.anchored) {
      const double maxShift = options.refresh.anchorMaxShift;
      const int rad = static_cast<int>(std::ceil(maxShift)) + 1;
      double as = s;
      double ar = r;
      const Sighting a = refineAnchorPose(coarsePos, rad, as, ar, thoroughRoll);
      const double px = std::max(coarse.geom.pixelX, coarse.geom.pixelY);
      Point2d coarseAnchor = coarsePos;
      bool coarseOk = false;
      // The designation, resampled for the current pose, must itself be textured (a smooth
      // feature magnified several times is not) for its peak to be trusted.
      vsr::TextureOptions anchorTexture = options.texture;
      anchorTexture.minStrongFraction = options.refresh.anchorMinStrongFraction;
      const bool textured = vsr::assessTexture(coarse.anchor.texture(), anchorTexture).textured;
      if (a.searched && textured && a.score >= options.refresh.anchorMinScore &&
          dist(a.pos, coarsePos) <= maxShift * px) {
        const double w = options.refresh.anchorWeight;
        coarseAnchor = Point2d{coarsePos.x + w * (a.pos.x - coarsePos.x),
                               coarsePos.y + w * (a.pos.y - coarsePos.y)};
        coarseOk = true;
        s = as;
        r = ar;
        noteScale(s, cycleNumber);
      }
      bool fovealOk = false;
      // After a roll jolt (thoroughRoll) the foveal template, rebuilt from its source for the
      // new roll, is the doubtful one and the coarse anchor's thorough roll refinement leads.
      const bool fovealLeads = fovealPosition && !thoroughRoll;
      bool fovealAnchor = foveal.active && fovealAnchorUsable(s);
      if (fovealAnchor) {
        const int frad = options.foveal.radius;
        const Point2d c = fovealLeads || !coarseOk ? pos : coarseAnchor;
        if (prepareFoveal(img, c, frad)) {
          const Sighting f = searchFoveal(anchorTemplate(foveal, s, r), c, frad);
          const bool ftex = vsr::assessTexture(foveal.anchor.texture(), anchorTexture).textured;
          // Two against one: when the tracked position and the coarse anchor agree and the
          // foveal anchor's peak is away from both, that peak is the outlier (a neighbouring
          // period of a regular texture such as brick, not parallax, which moves the coarse
          // anchor alone).
          const double agree = kAnchorAgreement * fovealPixel;
          const bool outvoted = coarseOk && dist(pos, coarseAnchor) <= agree &&
                                dist(f.pos, pos) > agree && dist(f.pos, coarseAnchor) > agree;
          if (f.searched && ftex && f.score >= options.refresh.anchorMinScore &&
              dist(f.pos, c) <= options.foveal.maxDisagreement * px && !outvoted) {
            const double w = options.refresh.anchorWeight;
            at = Point2d{pos.x + w * (f.pos.x - pos.x), pos.y + w * (f.pos.y - pos.y)};
            fovealOk = true;
          }
          // A foveal anchor without texture (a smooth feature magnified) measures nothing: the
          // coarse anchor then leads as when the anchor is too magnified to be built.
          fovealAnchor = ftex;
        }
      }
      if (fovealOk) {
        anchoredOut = true;
      } else if (coarseOk && (!fovealLeads || !fovealAnchor)) {
        at = coarseAnchor;
        anchoredOut = true;
      } else if (coarseOk) {
        // The foveal position stays; the coarse anchor only confirms it when it agrees to
        // within the levels' tolerance.
        anchoredOut = dist(coarseAnchor, pos) <= options.foveal.maxDisagreement * px;
      }
    }
    if (requireAnchor && !anchoredOut) return std::nullopt;
    captureSource(coarse, img, at, s, r);
    if (foveal.active) {
      // Follow the feature's size: the foveal window keeps its footprint on the feature.
      const double want = wantedFovealPixel(s);
      if (std::abs(std::log(want / fovealPixel)) > std::log(1.3)) configureFoveal(want);
      captureSource(foveal, img, at, s, r);
    }
    cyclesSinceRefresh = 0;
    return at;
  }

  // ---- one cycle ----------------------------------------------------------------------------

  vsr::TrackResult cycle(const vsr::GrayView& img) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!initialised) {
      throw vsr::InvalidArgument("vsrSignCorrelationTracker: track() before initTracking()");
    }
    if (img.size() != imageSize) {
      throw vsr::SizeError("vsrSignCorrelationTracker: image " + vsr::toString(img.size()) +
                           " differs from the " + vsr::toString(imageSize) + " designation image");
    }
    const vsr::TrackResult prev = result;
    vsr::TrackResult out;
    out.cycle = prev.cycle + 1;
    const Point2d hint = motionHint;
    motionHint = {};

    // Prediction.
    const bool lostBefore =
        prev.state == vsr::TrackState::kLost || prev.state == vsr::TrackState::kSearching;
    Point2d pred{prev.position.x + hint.x, prev.position.y + hint.y};
    if (options.search.predict && !lostBefore) {
      pred.x += velocity.x;
      pred.y += velocity.y;
    }
    double s = prev.scale;
    if (scaleHint) {
      s = *scaleHint;
      // A hint that takes over from the tracker's own estimate gives the magnification against
      // the designation; the current templates keep their appearance (their sources are
      // relabelled by the ratio, so they are rebuilt at the scale they were tracked at) and only
      // the anchors, rebuilt from the designation, follow the hint at once.
      const double was = std::clamp(prev.scale * (options.search.predict ? scaleRate : 1.0),
                                    options.scale.minScale, options.scale.maxScale);
      const double k = std::clamp(s, options.scale.minScale, options.scale.maxScale) / was;
      if (!scaleHinted && !lostBefore && std::abs(std::log(k)) > 1e-3) {
        coarse.sourceScale *= k;
        coarse.builtScale = kNaN;
        foveal.sourceScale *= k;
        foveal.builtScale = kNaN;
      }
    } else if (options.scale.enabled && options.search.predict && !lostBefore) {
      s *= scaleRate;
    }
    s = std::clamp(s, options.scale.minScale, options.scale.maxScale);
    if (!options.scale.enabled && !scaleHint) s = 1.0;
    double r = rollHint ? *rollHint : (options.roll.enabled ? prev.rollDeg : 0.0);

    scaleHinted = scaleHint.has_value();
    coarse.frontEnd.process(img, coarse.signs);

    if (lostBefore) {
      out = searchForLost(img, prev, pred, s, r);
    } else {
      out = trackCycle(img, prev, pred, s, r, hint);
    }
    out.cycle = prev.cycle + 1;
    result = out;
    result.micros =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return result;
  }

  vsr::TrackResult trackCycle(const vsr::GrayView& img, const vsr::TrackResult& prev, Point2d pred,
                              double s, double r, Point2d hint) {
    vsr::TrackResult out;
    out.cycle = prev.cycle + 1;
    const int misses = prev.misses;
    const bool wholeEveryCycle = options.search.radius == 0;
    const int radius =
        wholeEveryCycle ? kWhole : options.search.radius + options.search.growPerMiss * misses;

    // Coarse level.
    ensureTemplate(coarse, s, r);
    Sighting c = searchCoarse(coarse.templ, pred, radius);
    bool cOk = acceptNormal(c);
    const double decayRef = std::isfinite(coarse.refScore) ? coarse.refScore : 1.0;
    const bool decayed = !cOk || c.score < options.search.bankDecay * decayRef;
    if (decayed && (options.roll.enabled || options.scale.enabled)) {
      const int brad = cOk ? 2 : (radius == kWhole ? kWhole : radius);
      double bs = s;
      double br = r;
      const Sighting b = bankSearch(img, cOk ? c.pos : pred, brad, bs, br, c);
      out.bankSearched = true;
      // Recovering from a miss with many hypotheses needs the stricter score (the best of many
      // unrelated correlations is higher than that of one).
      const bool good = cOk ? acceptNormal(b) : b.score >= options.accept.reacquireScore;
      if (b.score > c.score && good) {
        c = b;
        cOk = true;
        if (std::abs(std::log(bs / s)) > 1e-6) noteScale(bs, prev.cycle + 1);
        s = bs;
        r = br;
        ensureTemplate(coarse, s, r);
      }
    }
    // Pose refinement on a mild decay (an approach, a small roll): the coarse template at
    // s / sqrt(step) and s * sqrt(step), and at r -+ step / 2, around the peak; a parabola on
    // each axis.
    if (cOk && !out.bankSearched && c.score < 0.96 * decayRef) {
      // Small moves only (half a probe step at most): the bank handles large changes.
      // A probe must beat the current pose by `noise` (more than the scores' noise).
      auto vertex = [&](double lo, double mid, double hi, double noise) {
        if (lo > mid + noise && lo >= hi) return -0.5;
        if (hi > mid + noise) return 0.5;
        if (lo - 2.0 * mid + hi > -noise) return 0.0;  // flat: no evidence
        return std::clamp(parabolaVertex(lo, mid, hi), -0.5, 0.5);
      };
      double ns = s;
      double nr = r;
      if (options.scale.enabled && !scaleHint) {
        const double st = std::sqrt(options.scale.step);
        const Sighting lo = searchCoarse(build(coarse, s / st, r), c.pos, 1);
        const Sighting hi = searchCoarse(build(coarse, s * st, r), c.pos, 1);
        const double v = vertex(lo.score, c.score, hi.score, kScaleProbeNoise);
        if (std::abs(v) > 0.05) ns = s * std::pow(st, v);
      }
      if (options.roll.enabled && !rollHint && options.roll.rangeDeg > 0.0) {
        const double h = 0.5 * options.roll.stepDeg;
        const Sighting lo = searchCoarse(build(coarse, s, r - h), c.pos, 1);
        const Sighting hi = searchCoarse(build(coarse, s, r + h), c.pos, 1);
        const double v = vertex(lo.score, c.score, hi.score, kRollProbeNoise);
        if (std::abs(v) > 0.05) nr = r + v * h;
      }
      if (ns != s || nr != r) {
        ensureTemplate(coarse, std::clamp(ns, options.scale.minScale, options.scale.maxScale), nr);
        const Sighting again = searchCoarse(coarse.templ, c.pos, 2);
        if (acceptNormal(again) && again.score >= c.score) {
          c = again;
          s = coarse.builtScale;
          r = coarse.builtRoll;
          if (ns != prev.scale) noteScale(s, out.cycle);

        } else {
          ensureTemplate(coarse, s, r);
        }
      }
    }
    if (!cOk && options.search.wholeImageFallback && radius != kWhole) {
      const Sighting w = searchCoarse(coarse.templ, pred, kWhole);
      out.wholeImageSearched = true;
      const bool nearEnough =
          options.accept.maxJump <= 0.0 || dist(w.pos, pred) <= options.accept.maxJump;
      if (acceptStrict(w) && nearEnough) {
        c = w;
        cOk = true;
      }
    }
    out.coarseScore = cOk ? c.score : 0.0;

    // Foveal level.
    Sighting f;
    bool fOk = false;
    if (foveal.active) {
      const Point2d centre = cOk ? c.pos : pred;
      const int frad = cOk ? options.foveal.radius : 2 * options.foveal.radius;
      ensureTemplate(foveal, s, r);
      if (prepareFoveal(img, centre, frad)) {
        f = searchFoveal(foveal.templ, centre, frad);
        const double px = std::max(coarse.geom.pixelX, coarse.geom.pixelY);
        if (cOk) {
          fOk = acceptNormal(f) && dist(f.pos, c.pos) <= options.foveal.maxDisagreement * px;
        } else {
          fOk = f.searched && f.score >= options.accept.reacquireScore;
        }
      }
    }
    out.fovealScore = fOk ? f.score : 0.0;

    const bool seen = cOk || fOk;
    if (seen) {
      out.position = fOk ? f.pos : c.pos;
      out.level = fOk ? vsr::TrackLevel::kFoveal : vsr::TrackLevel::kCoarse;
      out.score = cOk ? c.score : f.score;
      out.misses = 0;
      out.state = out.score >= options.accept.weakScore ? vsr::TrackState::kTracking
                                                        : vsr::TrackState::kWeak;
    } else {
      out.position = pred;
      out.level = vsr::TrackLevel::kNone;
      out.score = 0.0;
      out.misses = misses + 1;
      out.state =
          out.misses >= options.loss.lossCount ? vsr::TrackState::kLost : vsr::TrackState::kWeak;
    }
    out.scale = s;
    out.rollDeg = r;

    // Refresh.
    ++cyclesSinceRefresh;
    if (seen) {
      if (cyclesSinceRefresh == 1) {
        if (cOk && !std::isfinite(coarse.refScore)) coarse.refScore = c.score;
        if (fOk && !std::isfinite(foveal.refScore)) foveal.refScore = f.score;
      }
      bool doRefresh = false;
      switch (options.refresh.policy) {
        case vsr::RefreshPolicy::kEveryN:
          doRefresh = cyclesSinceRefresh >= options.refresh.everyN;
          break;
        case vsr::RefreshPolicy::kAdaptive: {
          const double cRef = std::isfinite(coarse.refScore) ? coarse.refScore : 1.0;
          const double fRef = std::isfinite(foveal.refScore) ? foveal.refScore : 1.0;
          const bool cDecay = cOk && c.score < options.refresh.scoreDecay * cRef;
          const bool fDecay =
              foveal.active && (!fOk || f.score < options.refresh.scoreDecay * fRef);
          const bool scaleMoved =
              std::abs(s / coarse.sourceScale - 1.0) > options.refresh.scaleChange;
          const bool rollMoved = std::abs(r - coarse.sourceRoll) > options.refresh.rollChangeDeg;
          doRefresh = cDecay || fDecay || scaleMoved || rollMoved || !cOk;
          break;
        }
        case vsr::RefreshPolicy::kNever: break;
      }
      // A doubtful sighting refreshes only when the designation confirms it (adaptive policy).
      const bool confident = out.score >= options.accept.weakScore;
      if (options.refresh.policy == vsr::RefreshPolicy::kAdaptive && !confident &&
          !options.refresh.anchored) {
        doRefresh = false;
      }
      if (doRefresh && options.refresh.policy != vsr::RefreshPolicy::kNever) {
        bool anchored = false;
        const bool requireAnchor =
            options.refresh.policy == vsr::RefreshPolicy::kAdaptive && !confident;
        double rs = s;
        double rr = r;
        const bool newRoll = out.bankSearched ||
                             std::abs(r - coarse.sourceRoll) > 0.5 * options.refresh.rollChangeDeg;
        if (const auto at = refresh(img, out.position, cOk ? c.pos : out.position,
                                    out.level == vsr::TrackLevel::kFoveal, rs, rr, out.cycle,
                                    requireAnchor, anchored, newRoll)) {
          out.position = *at;
          out.refreshed = true;
          out.anchored = anchored;
          out.scale = rs;
          out.rollDeg = rr;
        }
      }
    }

    // Motion model.
    if (seen) {
      const double a = options.search.velocitySmoothing;
      const Point2d d{out.position.x - prev.position.x - hint.x,
                      out.position.y - prev.position.y - hint.y};
      velocity = Point2d{a * d.x + (1.0 - a) * velocity.x, a * d.y + (1.0 - a) * velocity.y};
      lastSeen = out.position;
    } else {
      lastSeen = out.position;
    }
    if (out.state == vsr::TrackState::kLost) searchCycles = 0;
    return out;
  }

  vsr::TrackResult searchForLost(const vsr::GrayView& img, const vsr::TrackResult& prev,
                                 Point2d pred, double s, double r) {
    vsr::TrackResult out;
    out.cycle = prev.cycle + 1;
    lastSeen = pred;
    ++searchCycles;
    // Whole-image search with the current template, the designation and (roll enabled) rolled
    // designation templates.
    Sighting best;
    double bestR = r;
    ensureTemplate(coarse, s, r);
    best = searchCoarse(coarse.templ, pred, kWhole);
    std::vector<double> rolls{r};
    if (options.roll.enabled && !rollHint) {
      for (double d = options.roll.stepDeg; d <= options.roll.rangeDeg + 1e-9;
           d += options.roll.stepDeg) {
        rolls.push_back(r - d);
        rolls.push_back(r + d);
      }
    }
    for (double rr : rolls) {
      const Sighting a = searchCoarse(buildAnchor(coarse, s, rr), pred, kWhole);
      if (acceptStrict(a) && (!acceptStrict(best) || a.score > best.score)) {
        best = a;
        bestR = rr;
      }
    }
    out.wholeImageSearched = true;
    out.scale = s;
    if (acceptStrict(best)) {
      r = bestR;
      Point2d pos = best.pos;
      double fs = 0.0;
      if (foveal.active && prepareFoveal(img, pos, options.foveal.radius)) {
        // Re-acquisition: take the foveal template from the designation when it is still sharp.
        const vsr::SignTemplate t =
            fovealAnchorUsable(s) ? buildAnchor(foveal, s, r) : build(foveal, s, r);
        const Sighting f = searchFoveal(t, pos, options.foveal.radius);
        const double px = std::max(coarse.geom.pixelX, coarse.geom.pixelY);
        if (acceptNormal(f) && dist(f.pos, pos) <= options.foveal.maxDisagreement * px) {
          pos = f.pos;
          fs = f.score;
        }
      }
      bool anchored = false;
      // Restart from the designation at the re-acquired pose.
      const bool saveAnchored = options.refresh.anchored;
      options.refresh.anchored = true;
      pos = refresh(img, pos, best.pos, fs > 0.0, s, r, out.cycle, false, anchored).value_or(pos);
      out.scale = s;
      options.refresh.anchored = saveAnchored;
      out.position = pos;
      out.score = best.score;
      out.coarseScore = best.score;
      out.fovealScore = fs;
      out.level = fs > 0.0 ? vsr::TrackLevel::kFoveal : vsr::TrackLevel::kCoarse;
      out.state = best.score >= options.accept.weakScore ? vsr::TrackState::kTracking
                                                         : vsr::TrackState::kWeak;
      out.misses = 0;
      out.rollDeg = r;
      out.refreshed = true;
      out.anchored = anchored;
      velocity = {};
      scaleRate = 1.0;
      scaleHistory.clear();
      lastSeen = pos;
      searchCycles = 0;
      return out;
    }
    out.position = pred;
    out.state = vsr::TrackState::kSearching;
    out.misses = prev.misses + 1;
    out.rollDeg = r;
    return out;
  }

  [[nodiscard]] Point2d searchTarget() const {
    if (!initialised) return {};
    const vsr::TrackState st = result.state;
    if (st != vsr::TrackState::kLost && st != vsr::TrackState::kSearching) return result.position;
    const Point2d o = pattern.pixelOffset(pattern.indexAt(searchCycles), imageSize);
    return {lastSeen.x + o.x, lastSeen.y + o.y};
  }

  // Corners of the coarse template footprint and the foveal one (camera pixels).
  [[nodiscard]] std::array<Point2d, 4> box(const vsr::detail::LevelGeometry& g) const {
    const double hw = 0.5 * g.templateSize.width * g.pixelX;
    const double hh = 0.5 * g.templateSize.height * g.pixelY;
    const double a = result.rollDeg * std::numbers::pi / 180.0;
    const double ca = std::cos(a);
    const double sa = std::sin(a);
    std::array<Point2d, 4> out{};
    const double xs[4] = {-hw, hw, hw, -hw};
    const double ys[4] = {-hh, -hh, hh, hh};
    for (int k = 0; k < 4; ++k) {
      // Content rolled counter-clockwise on screen: (x, y) -> (c x + s y, -s x + c y).
      out[static_cast<std::size_t>(k)] = Point2d{result.position.x + ca * xs[k] + sa * ys[k],
                                                 result.position.y - sa * xs[k] + ca * ys[k]};
    }
    return out;
  }

  template <class Line, class Cross>
  void drawShapes(Line line, Cross cross) const {
    if (!initialised) return;
    auto poly = [&](const std::array<Point2d, 4>& c) {
      for (std::size_t k = 0; k < 4; ++k) {
        const Point2d a = c[k];
        const Point2d b = c[(k + 1) % 4];
        line(vpImagePoint(a.y, a.x), vpImagePoint(b.y, b.x));
      }
    };
    poly(box(coarse.geom));
    if (foveal.active) poly(box(foveal.geom));
    cross(vpImagePoint(result.position.y, result.position.x));
  }
};

// ---- public API ---------------------------------------------------------------------------------

vsrSignCorrelationTracker::vsrSignCorrelationTracker(const Options& options)
    : impl_(std::make_unique<Impl>(options)) {
  p.resize(3);
  p[2] = 1.0;
  cP.resize(3);
  cPAvailable = false;
}

vsrSignCorrelationTracker::~vsrSignCorrelationTracker() = default;
vsrSignCorrelationTracker::vsrSignCorrelationTracker(vsrSignCorrelationTracker&&) noexcept =
    default;
vsrSignCorrelationTracker& vsrSignCorrelationTracker::operator=(
    vsrSignCorrelationTracker&&) noexcept = default;

void vsrSignCorrelationTracker::setOptions(const Options& options) {
  options.validate();
  auto cam = impl_->cam;
  impl_ = std::make_unique<Impl>(options);
  impl_->cam = cam;
  updateVispMembers();
}

const vsrSignCorrelationTracker::Options& vsrSignCorrelationTracker::getOptions() const {
  return impl_->options;
}

void vsrSignCorrelationTracker::setCameraParameters(const vpCameraParameters& cam) {
  impl_->cam = cam;
  updateVispMembers();
}

bool vsrSignCorrelationTracker::hasCameraParameters() const {
  return impl_->cam.has_value();
}

void vsrSignCorrelationTracker::setDepth(double Z) {
  if (!std::isfinite(Z) || Z <= 0.0) {
    throw vsr::InvalidArgument("vsrSignCorrelationTracker::setDepth: depth " + std::to_string(Z) +
                               " must be finite and > 0 (metres)");
  }
  impl_->depth = Z;
  if (impl_->initialised) {
    if (!impl_->referenceDepth) impl_->referenceDepth = Z * impl_->result.scale;
    if (impl_->options.scale.enabled) impl_->scaleHint = *impl_->referenceDepth / Z;
  }
  updateVispMembers();
}

void vsrSignCorrelationTracker::initTracking(const vpImage<unsigned char>& I,
                                             const vpImagePoint& ip) {
  initTracking(vsr::view(I), Point2d{ip.get_j(), ip.get_i()});
}

void vsrSignCorrelationTracker::initTracking(const vsr::GrayView& image, Point2d position) {
  impl_->scaleHint.reset();
  impl_->referenceDepth.reset();
  impl_->designate(image, position);
  updateVispMembers();
}

void vsrSignCorrelationTracker::track(const vpImage<unsigned char>& I) {
  const vsr::TrackResult r = trackFrame(I);
  if (r.state == vsr::TrackState::kLost || r.state == vsr::TrackState::kSearching) {
    throw vpTrackingException(vpTrackingException::featureLostError,
                              "vsrSignCorrelationTracker: target " + vsr::trackStateName(r.state) +
                                  " after " + std::to_string(r.misses) +
                                  " below-threshold correlations");
  }
}

vsr::TrackResult vsrSignCorrelationTracker::trackFrame(const vpImage<unsigned char>& I) {
  return trackFrame(vsr::view(I));
}

vsr::TrackResult vsrSignCorrelationTracker::trackFrame(const vsr::GrayView& image) {
  vsr::TrackResult r = impl_->cycle(image);
  updateVispMembers();
  return r;
}

vpImagePoint vsrSignCorrelationTracker::getCog() const {
  return vpImagePoint(impl_->result.position.y, impl_->result.position.x);
}

double vsrSignCorrelationTracker::getScore() const {
  return impl_->result.score;
}
vsr::TrackState vsrSignCorrelationTracker::getState() const {
  return impl_->result.state;
}
double vsrSignCorrelationTracker::getScale() const {
  return impl_->result.scale;
}
double vsrSignCorrelationTracker::getRoll() const {
  return impl_->result.rollDeg;
}
const vsr::TrackResult& vsrSignCorrelationTracker::getResult() const {
  return impl_->result;
}
const vsr::DesignationReport& vsrSignCorrelationTracker::getDesignation() const {
  return impl_->report;
}

void vsrSignCorrelationTracker::setMotionHint(double du, double dv) {
  if (!std::isfinite(du) || !std::isfinite(dv)) {
    throw vsr::InvalidArgument("vsrSignCorrelationTracker::setMotionHint: (" + std::to_string(du) +
                               ", " + std::to_string(dv) + ") is not finite");
  }
  impl_->motionHint = Point2d{du, dv};
}

void vsrSignCorrelationTracker::setRollHint(double rollDeg) {
  if (!std::isfinite(rollDeg)) {
    throw vsr::InvalidArgument("vsrSignCorrelationTracker::setRollHint: roll is not finite");
  }
  impl_->rollHint = rollDeg;
}

void vsrSignCorrelationTracker::clearRollHint() {
  impl_->rollHint.reset();
}

void vsrSignCorrelationTracker::setScaleHint(double scale) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw vsr::InvalidArgument("vsrSignCorrelationTracker::setScaleHint: scale " +
                               std::to_string(scale) + " must be finite and > 0");
  }
  impl_->scaleHint = scale;
}

void vsrSignCorrelationTracker::clearScaleHint() {
  impl_->scaleHint.reset();
}

std::vector<Point2d> vsrSignCorrelationTracker::getTemplateOutline(vsr::TrackLevel level) const {
  const Impl& im = *impl_;
  if (!im.initialised) return {};
  if (level == vsr::TrackLevel::kFoveal && !im.foveal.active) return {};
  if (level == vsr::TrackLevel::kNone) return {};
  const auto c = im.box(level == vsr::TrackLevel::kFoveal ? im.foveal.geom : im.coarse.geom);
  return {c.begin(), c.end()};
}

vpImagePoint vsrSignCorrelationTracker::getSearchTarget() const {
  const Point2d t = impl_->searchTarget();
  return vpImagePoint(t.y, t.x);
}

int vsrSignCorrelationTracker::getSearchStep() const {
  const vsr::TrackState st = impl_->result.state;
  if (st != vsr::TrackState::kLost && st != vsr::TrackState::kSearching) return 0;
  return impl_->pattern.indexAt(impl_->searchCycles);
}

void vsrSignCorrelationTracker::display(const vpImage<unsigned char>& I, const vpColor& color,
                                        unsigned int thickness) const {
  if (I.display == nullptr) return;
  impl_->drawShapes(
      [&](const vpImagePoint& a, const vpImagePoint& b) {
        vpDisplay::displayLine(I, a, b, color, thickness);
      },
      [&](const vpImagePoint& c) { vpDisplay::displayCross(I, c, 15, color, thickness); });
}

void vsrSignCorrelationTracker::draw(vpImage<unsigned char>& I, unsigned char value,
                                     unsigned int thickness) const {
  impl_->drawShapes(
      [&](const vpImagePoint& a, const vpImagePoint& b) {
        vpImageDraw::drawLine(I, a, b, value, thickness);
      },
      [&](const vpImagePoint& c) { vpImageDraw::drawCross(I, c, 15, value, thickness); });
}

void vsrSignCorrelationTracker::draw(vpImage<vpRGBa>& I, const vpColor& color,
                                     unsigned int thickness) const {
  impl_->drawShapes(
      [&](const vpImagePoint& a, const vpImagePoint& b) {
        vpImageDraw::drawLine(I, a, b, color, thickness);
      },
      [&](const vpImagePoint& c) { vpImageDraw::drawCross(I, c, 15, color, thickness); });
}

void vsrSignCorrelationTracker::reset() {
  impl_->initialised = false;
  impl_->result = vsr::TrackResult{};
  impl_->scaleHint.reset();
  impl_->referenceDepth.reset();
  updateVispMembers();
}

void vsrSignCorrelationTracker::updateVispMembers() {
  const Impl& im = *impl_;
  p.resize(3);
  cP.resize(3);
  p[0] = 0.0;
  p[1] = 0.0;
  p[2] = 1.0;
  cPAvailable = false;
  if (!im.initialised || !im.cam) return;
  double x = 0.0;
  double y = 0.0;
  vpPixelMeterConversion::convertPoint(*im.cam, im.result.position.x, im.result.position.y, x, y);
  p[0] = x;
  p[1] = y;
  if (im.depth) {
    cP[0] = x * *im.depth;
    cP[1] = y * *im.depth;
    cP[2] = *im.depth;
    cPAvailable = true;
  }
}
