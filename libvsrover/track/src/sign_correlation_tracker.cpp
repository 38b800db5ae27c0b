// SPDX-License-Identifier: GPL-2.0-or-later
// The public face of vsrSignCorrelationTracker: ViSP members, hints, accessors and drawing. The
// tracking itself is in tracker_cycle.cpp and the parts it uses.
#include "vsrover/track/sign_correlation_tracker.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpTrackingException.h>

#include "tracker_impl.h"

#include "vsrover/core/error.h"
#include "vsrover/signal/adapt_visp.h"

namespace {

using vsr::Point2d;

// Corners (camera pixels) of the footprint of a template of geometry `g` at the position and
// roll of `r`.
std::array<Point2d, 4> box(const vsr::TrackResult& r, const vsr::detail::LevelGeometry& g) {
  const double hw = 0.5 * g.templateSize.width * g.pixelX;
  const double hh = 0.5 * g.templateSize.height * g.pixelY;
  const double a = r.rollDeg * std::numbers::pi / 180.0;
  const double ca = std::cos(a);
  const double sa = std::sin(a);
  std::array<Point2d, 4> out{};
  const double xs[4] = {-hw, hw, hw, -hw};
  const double ys[4] = {-hh, -hh, hh, hh};
  for (int k = 0; k < 4; ++k) {
    // Content rolled counter-clockwise on screen: (x, y) -> (c x + s y, -s x + c y).
    out[static_cast<std::size_t>(k)] =
        Point2d{r.position.x + ca * xs[k] + sa * ys[k], r.position.y - sa * xs[k] + ca * ys[k]};
  }
  return out;
}

// The coarse template's box, the foveal one's (when active) and a cross at the position, through
// `line(a, b)` and `cross(c)`; nothing before the designation.
template <class Line, class Cross>
void drawShapes(bool initialised, const vsr::detail::TemplateLevels& levels,
                const vsr::TrackResult& r, Line line, Cross cross) {
  if (!initialised) return;
  auto poly = [&](const std::array<Point2d, 4>& c) {
    for (std::size_t k = 0; k < 4; ++k) {
      const Point2d a = c[k];
      const Point2d b = c[(k + 1) % 4];
      line(vpImagePoint(a.y, a.x), vpImagePoint(b.y, b.x));
    }
  };
  poly(box(r, levels.coarse.geom));
  if (levels.foveal.active) poly(box(r, levels.foveal.geom));
  cross(vpImagePoint(r.position.y, r.position.x));
}

}  // namespace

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
  if (level == vsr::TrackLevel::kFoveal && !im.levels.foveal.active) return {};
  if (level == vsr::TrackLevel::kNone) return {};
  const auto c = box(
      im.result, level == vsr::TrackLevel::kFoveal ? im.levels.foveal.geom : im.levels.coarse.geom);
  return {c.begin(), c.end()};
}

vpImagePoint vsrSignCorrelationTracker::getSearchTarget() const {
  const Point2d t = impl_->searchTarget();
  return vpImagePoint(t.y, t.x);
}

int vsrSignCorrelationTracker::getSearchStep() const {
  const vsr::TrackState st = impl_->result.state;
  if (st != vsr::TrackState::kLost && st != vsr::TrackState::kSearching) return 0;
  return impl_->reacquisition.step();
}

void vsrSignCorrelationTracker::display(const vpImage<unsigned char>& I, const vpColor& color,
                                        unsigned int thickness) const {
  if (I.display == nullptr) return;
  drawShapes(
      impl_->initialised, impl_->levels, impl_->result,
      [&](const vpImagePoint& a, const vpImagePoint& b) {
        vpDisplay::displayLine(I, a, b, color, thickness);
      },
      [&](const vpImagePoint& c) { vpDisplay::displayCross(I, c, 15, color, thickness); });
}

void vsrSignCorrelationTracker::draw(vpImage<unsigned char>& I, unsigned char value,
                                     unsigned int thickness) const {
  drawShapes(
      impl_->initialised, impl_->levels, impl_->result,
      [&](const vpImagePoint& a, const vpImagePoint& b) {
        vpImageDraw::drawLine(I, a, b, value, thickness);
      },
      [&](const vpImagePoint& c) { vpImageDraw::drawCross(I, c, 15, value, thickness); });
}

void vsrSignCorrelationTracker::draw(vpImage<vpRGBa>& I, const vpColor& color,
                                     unsigned int thickness) const {
  drawShapes(
      impl_->initialised, impl_->levels, impl_->result,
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
