// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/range_correlator.h"

#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/stereo/rotate.h"

namespace vsr {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("range correlator: " + message);
}

}  // namespace

std::string disparityStatusName(DisparityStatus s) {
  switch (s) {
    case DisparityStatus::kOk: return "ok";
    case DisparityStatus::kOutsideImage: return "outside-image";
    case DisparityStatus::kLowTexture: return "low-texture";
    case DisparityStatus::kLowScore: return "low-score";
    case DisparityStatus::kAmbiguous: return "ambiguous";
    case DisparityStatus::kAtSearchLimit: return "at-search-limit";
  }
  return "unknown";
}

void RangeCorrelatorOptions::validate() const {
  frontEnd.validate();
  texture.validate();
  require(templateSize.width >= SignTemplate::kMinSide &&
              templateSize.width <= SignTemplate::kMaxSide &&
              templateSize.height >= SignTemplate::kMinSide &&
              templateSize.height <= SignTemplate::kMaxSide,
          "templateSize " + toString(templateSize) + " is outside " +
              std::to_string(SignTemplate::kMinSide) + ".." +
              std::to_string(SignTemplate::kMaxSide) + " per side");
  require(std::isfinite(minDisparity) && std::isfinite(maxDisparity) && maxDisparity > minDisparity,
          "disparity range [" + formatNumber(minDisparity, 3) + ", " +
              formatNumber(maxDisparity, 3) + "] must be finite with maxDisparity > minDisparity");
  require(
      std::isfinite(verticalTolerance) && verticalTolerance >= 0.0 && verticalTolerance <= 256.0,
      "verticalTolerance " + formatNumber(verticalTolerance, 3) + " must be in [0, 256] rows");
  require(std::isfinite(minScore) && minScore >= 0.5 && minScore <= 1.0,
          "minScore " + formatNumber(minScore, 3) + " must be in [0.5, 1]");
  require(std::isfinite(minMargin) && minMargin >= 0.0 && minMargin <= 0.5,
          "minMargin " + formatNumber(minMargin, 3) + " must be in [0, 0.5]");
  require(std::isfinite(rollDeg) && std::abs(rollDeg) <= 45.0,
          "rollDeg " + formatNumber(rollDeg, 3) + " must be in [-45, 45] degrees");
}

RangeCorrelatorOptions RangeCorrelatorOptions::fullResolution() {
  RangeCorrelatorOptions o;
  o.frontEnd.subsample = std::nullopt;
  o.frontEnd.dog = DogOptions{4, 8};
  o.templateSize = Size{48, 48};
  return o;
}

RangeCorrelator::RangeCorrelator(const RangeCorrelatorOptions& options)
    : options_(options), frontEnd_((options.validate(), options.frontEnd)) {}

void RangeCorrelator::setRoll(double degrees) {
  RangeCorrelatorOptions o = options_;
  o.rollDeg = degrees;
  o.validate();
  options_ = o;
}

void RangeCorrelator::setImages(const GrayView& left, const GrayView& right) {
  if (left.empty() || right.empty()) {
    throw InvalidArgument("range correlator: a stereo image is empty");
  }
  if (left.size() != right.size()) {
    throw SizeError("range correlator: left image " + toString(left.size()) + " and right image " +
                    toString(right.size()) + " differ in size");
  }
  frontEnd_.process(left, leftSigns_);
  if (options_.rollDeg != 0.0) {
    rotateImage(right, -options_.rollDeg, rotated_);
    frontEnd_.process(view(rotated_), rightSigns_);
  } else {
    frontEnd_.process(right, rightSigns_);
  }
}

DisparityMeasurement RangeCorrelator::measure(const GrayView& left, const GrayView& right,
                                              Point2d leftPixel) {
  setImages(left, right);
  return measure(leftPixel);
}

DisparityMeasurement RangeCorrelator::measure(Point2d leftPixel) {
  if (!hasImages()) throw InvalidArgument("range correlator: measure() before setImages()");
  DisparityMeasurement out;
  out.disparity = std::numeric_limits<double>::quiet_NaN();
  const Size source = leftSigns_.info().source;
  if (!std::isfinite(leftPixel.x) || !std::isfinite(leftPixel.y) || leftPixel.x < -0.5 ||
      leftPixel.y < -0.5 || leftPixel.x > source.width - 0.5 || leftPixel.y > source.height - 0.5) {
    out.reason = "point (" + formatNumber(leftPixel.x, 3) + ", " + formatNumber(leftPixel.y, 3) +
                 ") is outside the " + toString(source) + " image";
    return out;
  }
  const Point2d p = leftSigns_.fromSource(leftPixel);
  const int ax = static_cast<int>(std::lround(p.x));
  const int ay = static_cast<int>(std::lround(p.y));
  const Size t = options_.templateSize;
  const Rect r{ax - t.width / 2, ay - t.height / 2, t.width, t.height};
  if (!Rect{0, 0, leftSigns_.width(), leftSigns_.height()}.contains(r)) {
    out.left = leftSigns_.toSource(Point2d{static_cast<double>(ax), static_cast<double>(ay)});
    out.reason = "a " + toString(t) + " template at (" + formatNumber(leftPixel.x, 3) + ", " +
                 formatNumber(leftPixel.y, 3) + ") crosses the border of the " +
                 toString(leftSigns_.size()) + " working image";
    return out;
  }
  const SignTemplate templ = SignTemplate::cut(leftSigns_, ax, ay, t);
  return measure(templ, Point2d{static_cast<double>(ax), static_cast<double>(ay)});
}

DisparityMeasurement RangeCorrelator::measure(const SignTemplate& templ, Point2d anchor) {
  if (!hasImages()) throw InvalidArgument("range correlator: measure() before setImages()");
  DisparityMeasurement out;
  out.disparity = std::numeric_limits<double>::quiet_NaN();
  out.left = rightSigns_.toSource(anchor);
  out.texture = templ.texture();

  const double sx = rightSigns_.scaleX();
  const double sy = rightSigns_.scaleY();
  const auto x0 = static_cast<int>(std::floor(anchor.x - options_.maxDisparity / sx));
  const auto x1 = static_cast<int>(std::ceil(anchor.x - options_.minDisparity / sx));
  const auto vy = static_cast<int>(std::ceil(options_.verticalTolerance / sy - 1e-9));
  const auto ay = static_cast<int>(std::lround(anchor.y));
  const Rect band{x0, ay - vy, x1 - x0 + 1, 2 * vy + 1};
  const Rect window = band.intersect(Correlator::validAnchors(templ, rightSigns_));
  if (window.empty()) {
    out.reason = "the epipolar band (disparity " + formatNumber(options_.minDisparity, 3) + ".." +
                 formatNumber(options_.maxDisparity, 3) + " px) lies outside the right image";
    return out;
  }
  SearchOptions so;
  so.window = window;
  so.subpixel = options_.subpixel;
  const Match m = correlator_.search(templ, rightSigns_, so);
  out.match = m;
  out.right = rightSigns_.toSource(m.position);
  out.disparity = out.left.x - out.right.x;
  out.verticalOffset = out.right.y - out.left.y;
  out.score = m.normalizedScore();
  const double rival = m.second ? m.second->score : 0.5 * m.maxScore;
  out.margin = (m.best.score - rival) / m.maxScore;
  out.ratio = m.ratio();

  const TextureVerdict tv = assessTexture(out.texture, options_.texture);
  const bool atLimit = window.width > 1 && (m.best.x == window.x || m.best.x == window.right() - 1);
  if (options_.requireTexture && !tv.textured) {
    out.status = DisparityStatus::kLowTexture;
    out.reason = "left template: " + tv.reason;
  } else if (out.score < options_.minScore) {
    out.status = DisparityStatus::kLowScore;
    out.reason = "best score " + formatNumber(out.score, 3) + " is below the minimum " +
                 formatNumber(options_.minScore, 3);
  } else if (out.margin < options_.minMargin) {
    out.status = DisparityStatus::kAmbiguous;
    out.reason =
        "second peak at disparity " +
        formatNumber((anchor.x - (m.second ? m.second->x : 0)) * sx, 3) + " px scores " +
        formatNumber(m.second ? static_cast<double>(m.second->score) / m.maxScore : 0.0, 3) +
        ": margin " + formatNumber(out.margin, 3) + " is below the minimum " +
        formatNumber(options_.minMargin, 3);
  } else if (atLimit) {
    out.status = DisparityStatus::kAtSearchLimit;
    out.reason = "best peak at disparity " + formatNumber(out.disparity, 3) +
                 " px lies on the end of the searched range (the match may lie beyond it)";
  } else {
    out.status = DisparityStatus::kOk;
  }
  out.valid = out.status == DisparityStatus::kOk;
  return out;
}

std::optional<Point2d> RangeCorrelator::mostTexturedPoint(const Rect& region, int step) const {
  if (!hasImages())
    throw InvalidArgument("range correlator: mostTexturedPoint() before setImages()");
  if (step < 1) throw InvalidArgument("mostTexturedPoint: step " + std::to_string(step) + " < 1");
  const Point2d a =
      leftSigns_.fromSource(Point2d{static_cast<double>(region.x), static_cast<double>(region.y)});
  const Point2d b = leftSigns_.fromSource(
      Point2d{static_cast<double>(region.right() - 1), static_cast<double>(region.bottom() - 1)});
  const Size t = options_.templateSize;
  const Rect valid{t.width / 2, t.height / 2, leftSigns_.width() - t.width + 1,
                   leftSigns_.height() - t.height + 1};
  const Rect anchors =
      Rect{static_cast<int>(std::ceil(a.x)), static_cast<int>(std::ceil(a.y)),
           static_cast<int>(std::floor(b.x)) - static_cast<int>(std::ceil(a.x)) + 1,
           static_cast<int>(std::floor(b.y)) - static_cast<int>(std::ceil(a.y)) + 1}
          .intersect(valid);
  if (anchors.empty()) return std::nullopt;
  const double cx = anchors.x + (anchors.width - 1) / 2.0;
  const double cy = anchors.y + (anchors.height - 1) / 2.0;
  std::optional<std::tuple<double, double, double>> best;
  Point2d bestPoint;
  for (int y = anchors.y; y < anchors.bottom(); y += step) {
    for (int x = anchors.x; x < anchors.right(); x += step) {
      const TextureReport r = SignTemplate::cut(leftSigns_, x, y, t).texture();
      const auto key = std::make_tuple(r.strongFraction.value_or(0.0), r.signBalance,
                                       -((x - cx) * (x - cx) + (y - cy) * (y - cy)));
      if (!best || key > *best) {
        best = key;
        bestPoint = Point2d{static_cast<double>(x), static_cast<double>(y)};
      }
    }
  }
  return leftSigns_.toSource(bestPoint);
}

}  // namespace vsr
