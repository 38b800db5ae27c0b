// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/overlay.h"

#include <opencv2/imgproc.hpp>

#include "canvas.h"
#include "png_mat.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/report/png.h"

namespace vsr::report {
namespace {

void checkScale(int scale) {
  if (scale < 1 || scale > Overlay::kMaxScale) {
    throw InvalidArgument("Overlay: scale " + std::to_string(scale) + " is outside 1 .. " +
                          std::to_string(Overlay::kMaxScale));
  }
}

void checkThickness(const char* what, int thickness) {
  if (thickness < 1 || thickness > 20) {
    throw InvalidArgument(std::string("Overlay::") + what + ": thickness " +
                          std::to_string(thickness) + " is outside 1 .. 20");
  }
}

RgbImage upscale(const RgbImage& in, int scale) {
  if (scale == 1) return in;
  RgbImage out(in.width() * scale, in.height() * scale);
  cv::Mat src(in.height(), in.width(), CV_8UC3, const_cast<Rgb*>(in.data()));
  cv::Mat dst = detail::asMat(out);
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_NEAREST);
  return out;
}

}  // namespace

Overlay::Overlay(GrayView image, int scale) : scale_(scale) {
  if (image.empty()) throw InvalidArgument("Overlay: the image is empty");
  checkScale(scale);
  image_ = upscale(toRgb(image), scale);
}

Overlay::Overlay(const GrayImage& image, int scale) : scale_(scale) {
  if (image.empty()) throw InvalidArgument("Overlay: the image is empty");
  checkScale(scale);
  image_ = upscale(toRgb(view(image)), scale);
}

Overlay::Overlay(const RgbImage& image, int scale) : scale_(scale) {
  if (image.empty()) throw InvalidArgument("Overlay: the image is empty");
  checkScale(scale);
  image_ = upscale(image, scale);
}

Point2d Overlay::toPixel(Point2d p) const {
  return Point2d{(p.x + 0.5) * scale_ - 0.5, (p.y + 0.5) * scale_ - 0.5};
}

Overlay& Overlay::cross(Point2d centre, Rgb color, int halfSize, int thickness) {
  checkThickness("cross", thickness);
  if (halfSize < 1) {
    throw InvalidArgument("Overlay::cross: halfSize " + std::to_string(halfSize) + " must be >= 1");
  }
  detail::Canvas c(detail::asMat(image_));
  const Point2d p = toPixel(centre);
  c.line({p.x - halfSize, p.y}, {p.x + halfSize, p.y}, color, thickness);
  c.line({p.x, p.y - halfSize}, {p.x, p.y + halfSize}, color, thickness);
  return *this;
}

Overlay& Overlay::rectangle(const Rect& r, Rgb color, int thickness) {
  checkThickness("rectangle", thickness);
  if (r.empty()) return *this;
  detail::Canvas c(detail::asMat(image_));
  // The outline runs along the outer pixel edges of the covered block, inside it.
  c.rectOutline(Rect{r.x * scale_, r.y * scale_, r.width * scale_, r.height * scale_}, color,
                thickness);
  return *this;
}

Overlay& Overlay::circle(Point2d centre, double radius, Rgb color, int thickness) {
  checkThickness("circle", thickness);
  if (!(radius > 0.0)) {
    throw InvalidArgument("Overlay::circle: radius " + formatNumber(radius) + " must be > 0");
  }
  detail::Canvas c(detail::asMat(image_));
  c.circle(toPixel(centre), radius * scale_, color, thickness);
  return *this;
}

Overlay& Overlay::polyline(const std::vector<Point2d>& points, Rgb color, bool closed,
                           int thickness) {
  checkThickness("polyline", thickness);
  if (points.size() < 2) return *this;
  std::vector<Point2d> px;
  px.reserve(points.size());
  for (const Point2d& p : points) px.push_back(toPixel(p));
  detail::Canvas c(detail::asMat(image_));
  c.polyline(px, color, thickness, Dash::kSolid, closed);
  return *this;
}

Overlay& Overlay::text(Point2d topLeft, const std::string& s, Rgb color, double fontScale) {
  if (!(fontScale > 0.0 && fontScale <= 10.0)) {
    throw InvalidArgument("Overlay::text: fontScale " + formatNumber(fontScale) +
                          " is outside (0, 10]");
  }
  detail::Canvas c(detail::asMat(image_));
  const Point2d p = toPixel(topLeft);
  const detail::Font f{fontScale, 1};
  c.text(s, {p.x + 1, p.y + 1}, f, colors::kBlack);
  c.text(s, p, f, color);
  return *this;
}

void Overlay::save(const std::filesystem::path& path) const {
  saveRgb(path, image_);
}

}  // namespace vsr::report
