// SPDX-License-Identifier: GPL-2.0-or-later
#include "template_levels.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "vsrover/signal/subsample.h"

namespace vsr::detail {
namespace {

// Poses closer than this share a template (0.8% of scale moves the template's edge by 0.13
// pixels; 0.3 deg moves its corner by 0.12).
bool samePose(double s0, double r0, double s1, double r1) {
  return std::isfinite(s0) && std::abs(std::log(s1 / s0)) < 0.008 && std::abs(r1 - r0) < 0.3;
}

}  // namespace

void TemplateLevels::setUp(Size image) {
  coarse = Level{};
  coarse.active = true;
  coarse.frontEnd = SignFrontEnd(options_.frontEnd);
  options_.frontEnd.validateFor(image);
  const Size work = options_.frontEnd.subsample.value_or(image);
  coarse.geom.pixelX = static_cast<double>(image.width) / work.width;
  coarse.geom.pixelY = static_cast<double>(image.height) / work.height;
  coarse.geom.dog = options_.frontEnd.dog;
  coarse.geom.weakThreshold = options_.frontEnd.weakThreshold;
  coarse.geom.templateSize = options_.templateSize;

  foveal = Level{};
  foveal.active = options_.foveal.enabled;
  foveal.geom.dog = options_.foveal.dog;
  foveal.geom.weakThreshold = options_.foveal.weakThreshold;
  foveal.geom.templateSize = options_.foveal.templateSize;
  configureFoveal(1.0);
}

double TemplateLevels::maxFovealPixel() const {
  return std::max(1.0, std::min(coarse.geom.pixelX, coarse.geom.pixelY) / 1.25);
}

void TemplateLevels::configureFoveal(double pixel) {
  const Size t = foveal.geom.templateSize;
  const int m = foveal.geom.dog.outer / 2 + 1;
  const int reach = 2 * options_.foveal.radius;  // the widest foveal search
  const Size work{t.width + 2 * reach + 2 * m + 1, t.height + 2 * reach + 2 * m + 1};
  FrontEndOptions fo;
  fo.dog = options_.foveal.dog;
  fo.weakThreshold = options_.foveal.weakThreshold;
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
  foveal.frontEnd = SignFrontEnd(fo);
  foveal.geom.pixelX = static_cast<double>(fovealCrop.width) / work.width;
  foveal.geom.pixelY = static_cast<double>(fovealCrop.height) / work.height;
  foveal.builtScale = kNaN;
  foveal.anchorScale = kNaN;
  // A sign image of this level's resolution, to make templates before the first window.
  foveal.like = SignImage(work, true, SignImageInfo{fovealCrop, fo.dog, fo.weakThreshold});
}

double TemplateLevels::wantedFovealPixel(double s) const {
  if (!options_.foveal.followScale) return fovealPixel;
  return std::clamp(fovealPixel0 * s, 1.0, maxFovealPixel());
}

bool TemplateLevels::fovealAnchorUsable(double s) const {
  return fovealPixel / s >= 1.0 / options_.foveal.anchorMaxScale - 1e-9;
}

bool TemplateLevels::prepareFoveal(const GrayView& img, Point2d c) {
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

double TemplateLevels::coarsePixel() const {
  return std::max(coarse.geom.pixelX, coarse.geom.pixelY);
}

double TemplateLevels::maxRollDeg() const {
  return options_.roll.enabled ? options_.roll.rangeDeg + options_.roll.stepDeg + 2.0 : 2.0;
}

void TemplateLevels::captureDesignation(const GrayView& img, Point2d p) {
  designated = p;
  const Point2d h = sourceHalfExtent(coarse.geom, options_.scale.minScale, maxRollDeg());
  const int x0 = static_cast<int>(std::floor(p.x - h.x));
  const int y0 = static_cast<int>(std::floor(p.y - h.y));
  designation.capture(img, Rect{x0, y0, static_cast<int>(std::ceil(2 * h.x)) + 2,
                                static_cast<int>(std::ceil(2 * h.y)) + 2});
}

void TemplateLevels::captureSource(Level& level, const GrayView& img, Point2d c, double scale,
                                   double roll) {
  const Point2d h = sourceHalfExtent(level.geom, 0.7, maxRollDeg());
  const GrayImage& sub = level.frontEnd.subsampled();
  if (&level == &coarse && !sub.empty()) {
    // The coarse level's own subsampled image: templates near the capture pose are then
    // bilinear samples of it (fast), and it holds what the coarse level sees.
    const double px = level.geom.pixelX;
    const double py = level.geom.pixelY;
    const int x0 = static_cast<int>(std::floor((c.x - h.x) / px));
    const int y0 = static_cast<int>(std::floor((c.y - h.y) / py));
    const int x1 = static_cast<int>(std::ceil((c.x + h.x) / px));
    const int y1 = static_cast<int>(std::ceil((c.y + h.y) / py));
    level.source.capture(view(sub), Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1}, px, py);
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
      subsampleArea(img.crop(r), small, sourceScratch_);
      level.source.capture(view(sourceScratch_), Rect{0, 0, small.width, small.height},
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

SignTemplate TemplateLevels::build(const Level& level, double scale, double roll) {
  return buildTemplate(level.source, level.sourceCentre, scale / level.sourceScale,
                       roll - level.sourceRoll, level.geom, level.like, scratch_);
}

SignTemplate TemplateLevels::buildAnchor(const Level& level, double scale, double roll) {
  return buildTemplate(designation, designated, scale, roll, level.geom, level.like, scratch_);
}

void TemplateLevels::ensureTemplate(Level& level, double scale, double roll) {
  if (samePose(level.builtScale, level.builtRoll, scale, roll)) return;
  level.templ = build(level, scale, roll);
  level.builtScale = scale;
  level.builtRoll = roll;
}

const SignTemplate& TemplateLevels::anchorTemplate(Level& level, double scale, double roll) {
  if (!samePose(level.anchorScale, level.anchorRoll, scale, roll)) {
    level.anchor = buildAnchor(level, scale, roll);
    level.anchorScale = scale;
    level.anchorRoll = roll;
  }
  return level.anchor;
}

}  // namespace vsr::detail
