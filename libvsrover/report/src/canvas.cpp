// SPDX-License-Identifier: GPL-2.0-or-later
#include "canvas.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vsr::report::detail {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kOne = 1 << kShift;
constexpr int kFace = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar scalar(Rgb c) {
  return cv::Scalar(c.r, c.g, c.b);
}

cv::Point fixedPoint(Point2d p) {
  return cv::Point(static_cast<int>(std::lround(p.x * kOne)),
                   static_cast<int>(std::lround(p.y * kOne)));
}

// On and off lengths of a dash pattern for a line of \p thickness (0 for solid).
std::pair<double, double> dashPattern(Dash dash, int thickness) {
  const double t = std::max(1, thickness);
  switch (dash) {
    case Dash::kDashed: return {6.0 + 3.0 * t, 3.0 + 2.0 * t};
    case Dash::kDotted: return {1.0 + 0.5 * t, 2.0 + 2.0 * t};
    case Dash::kSolid: break;
  }
  return {0.0, 0.0};
}

}  // namespace

Size textSize(const std::string& text, Font font) {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(text, kFace, font.scale, font.thickness, &baseline);
  return Size{s.width, s.height + baseline};
}

cv::Mat asMat(RgbImage& image) {
  return cv::Mat(image.height(), image.width(), CV_8UC3, image.data());
}

RgbImage toRgbImage(const cv::Mat& rgb) {
  RgbImage out(rgb.cols, rgb.rows);
  cv::Mat dst = asMat(out);
  rgb.copyTo(dst);
  return out;
}

Canvas::Canvas(cv::Mat rgb) : mat_(std::move(rgb)) {}

void Canvas::fill(Rgb color) {
  mat_.setTo(scalar(color));
}

void Canvas::fillRect(const Rect& r, Rgb color, double alpha) {
  const cv::Rect cr = cv::Rect(r.x, r.y, r.width, r.height) & cv::Rect(0, 0, mat_.cols, mat_.rows);
  if (cr.empty()) return;
  cv::Mat roi = mat_(cr);
  if (alpha >= 1.0) {
    roi.setTo(scalar(color));
  } else {
    cv::Mat solid(roi.size(), roi.type(), scalar(color));
    cv::addWeighted(solid, alpha, roi, 1.0 - alpha, 0.0, roi);
  }
}

void Canvas::rectOutline(const Rect& r, Rgb color, int thickness) {
  if (r.empty()) return;
  for (int i = 0; i < thickness; ++i) {
    const Rect inner{r.x + i, r.y + i, r.width - 2 * i, r.height - 2 * i};
    if (inner.empty()) break;
    fillRect(Rect{inner.x, inner.y, inner.width, 1}, color);
    fillRect(Rect{inner.x, inner.bottom() - 1, inner.width, 1}, color);
    fillRect(Rect{inner.x, inner.y, 1, inner.height}, color);
    fillRect(Rect{inner.right() - 1, inner.y, 1, inner.height}, color);
  }
}

Box Canvas::clipBox(double margin) const {
  return Box{-margin, -margin, mat_.cols - 1 + margin, mat_.rows - 1 + margin};
}

void Canvas::segment(Point2d a, Point2d b, const cv::Scalar& color, int thickness) {
  if (!clipSegment(a, b, clipBox(2.0 + thickness))) return;
  cv::line(mat_, fixedPoint(a), fixedPoint(b), color, thickness, cv::LINE_AA, kShift);
}

void Canvas::line(Point2d a, Point2d b, Rgb color, int thickness) {
  segment(a, b, scalar(color), thickness);
}

void Canvas::polyline(const std::vector<Point2d>& points, Rgb color, int thickness, Dash dash,
                      bool closed) {
  if (points.size() < 2) return;
  const cv::Scalar c = scalar(color);
  const auto [on, off] = dashPattern(dash, thickness);
  const double period = on + off;
  const Box box = clipBox(2.0 + thickness);
  double phase = 0.0;  // distance along the pattern at the start of the current segment
  const std::size_t n = closed ? points.size() + 1 : points.size();
  for (std::size_t i = 1; i < n; ++i) {
    const Point2d p = points[i - 1];
    const Point2d q = points[i % points.size()];
    const double length = std::hypot(q.x - p.x, q.y - p.y);
    if (!std::isfinite(length)) continue;
    if (period <= 0.0) {
      segment(p, q, c, thickness);
      continue;
    }
    Point2d a = p;
    Point2d b = q;
    double ta = 0.0;
    double tb = 0.0;
    if (length > 0.0 && clipSegment(a, b, box, &ta, &tb)) {
      // Walk the visible part only, starting at the pattern position where it begins.
      double s = ta * length;
      const double end = tb * length;
      double pos = std::fmod(phase + s, period);
      while (s < end) {
        const bool drawing = pos < on;
        const double run = std::min(end - s, drawing ? on - pos : period - pos);
        if (drawing) {
          const double u0 = s / length;
          const double u1 = (s + run) / length;
          segment(Point2d{p.x + u0 * (q.x - p.x), p.y + u0 * (q.y - p.y)},
                  Point2d{p.x + u1 * (q.x - p.x), p.y + u1 * (q.y - p.y)}, c, thickness);
        }
        s += run;
        pos = std::fmod(pos + run, period);
      }
    }
    phase = std::fmod(phase + length, period);
  }
}

void Canvas::circle(Point2d centre, double radius, Rgb color, int thickness) {
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !(radius > 0.0)) return;
  const Box box = clipBox(radius + 2.0 + std::max(thickness, 0));
  if (centre.x < box.x0 || centre.x > box.x1 || centre.y < box.y0 || centre.y > box.y1) return;
  cv::circle(mat_, fixedPoint(centre), static_cast<int>(std::lround(radius * kOne)), scalar(color),
             thickness < 0 ? cv::FILLED : thickness, cv::LINE_AA, kShift);
}

void Canvas::marker(Point2d c, Marker marker, int radius, Rgb color) {
  const double r = radius;
  const Box box = clipBox(r + 3.0);
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || c.x < box.x0 || c.x > box.x1 || c.y < box.y0 ||
      c.y > box.y1) {
    return;
  }
  auto filled = [&](std::initializer_list<Point2d> corners) {
    std::vector<cv::Point> pts;
    for (const Point2d& d : corners) pts.push_back(fixedPoint(Point2d{c.x + d.x, c.y + d.y}));
    cv::fillConvexPoly(mat_, pts, scalar(color), cv::LINE_AA, kShift);
  };
  const int stroke = std::max(1, radius / 3);
  switch (marker) {
    case Marker::kCircle: circle(c, r, color, -1); break;
    case Marker::kSquare: filled({{-r, -r}, {r, -r}, {r, r}, {-r, r}}); break;
    case Marker::kTriangle: filled({{0, -1.2 * r}, {1.1 * r, 0.8 * r}, {-1.1 * r, 0.8 * r}}); break;
    case Marker::kDiamond:
      filled({{0, -1.3 * r}, {1.3 * r, 0}, {0, 1.3 * r}, {-1.3 * r, 0}});
      break;
    case Marker::kCross:
      line({c.x - r, c.y - r}, {c.x + r, c.y + r}, color, stroke);
      line({c.x - r, c.y + r}, {c.x + r, c.y - r}, color, stroke);
      break;
    case Marker::kPlus:
      line({c.x - 1.2 * r, c.y}, {c.x + 1.2 * r, c.y}, color, stroke);
      line({c.x, c.y - 1.2 * r}, {c.x, c.y + 1.2 * r}, color, stroke);
      break;
  }
}

void Canvas::blendMask(const cv::Mat& mask, cv::Point topLeft, Rgb color, double alpha) {
  const cv::Rect target = cv::Rect(topLeft, mask.size()) & cv::Rect(0, 0, mat_.cols, mat_.rows);
  if (target.empty()) return;
  const cv::Mat m = mask(cv::Rect(target.tl() - topLeft, target.size()));
  cv::Mat dst = mat_(target);
  const double cr = color.r;
  const double cg = color.g;
  const double cb = color.b;
  for (int y = 0; y < m.rows; ++y) {
    const auto* mrow = m.ptr<std::uint8_t>(y);
    auto* drow = dst.ptr<cv::Vec3b>(y);
    for (int x = 0; x < m.cols; ++x) {
      if (mrow[x] == 0) continue;
      const double a = alpha * mrow[x] / 255.0;
      cv::Vec3b& px = drow[x];
      px[0] = cv::saturate_cast<std::uint8_t>(px[0] + a * (cr - px[0]));
      px[1] = cv::saturate_cast<std::uint8_t>(px[1] + a * (cg - px[1]));
      px[2] = cv::saturate_cast<std::uint8_t>(px[2] + a * (cb - px[2]));
    }
  }
}

void Canvas::fillPolygon(const std::vector<Point2d>& polygon, Rgb color, double alpha) {
  const std::vector<Point2d> clipped = clipPolygon(polygon, clipBox(2.0));
  if (clipped.empty()) return;
  std::vector<cv::Point> pts;
  pts.reserve(clipped.size());
  for (const Point2d& p : clipped) pts.push_back(fixedPoint(p));
  cv::Mat mask = cv::Mat::zeros(mat_.size(), CV_8UC1);
  const cv::Point* ptr = pts.data();
  const int count = static_cast<int>(pts.size());
  cv::fillPoly(mask, &ptr, &count, 1, cv::Scalar(255), cv::LINE_AA, kShift);
  blendMask(mask, cv::Point(0, 0), color, alpha);
}

void Canvas::text(const std::string& s, Point2d anchor, Font font, Rgb color, HAlign h, VAlign v) {
  if (s.empty()) return;
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(s, kFace, font.scale, font.thickness, &baseline);
  double x = anchor.x;
  if (h == HAlign::kCenter) x -= sz.width / 2.0;
  if (h == HAlign::kRight) x -= sz.width;
  double base = anchor.y;  // baseline row
  if (v == VAlign::kTop) base += sz.height;
  if (v == VAlign::kCenter) base += sz.height / 2.0;
  if (v == VAlign::kBottom) base -= baseline;
  cv::putText(mat_, s,
              cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(base))),
              kFace, font.scale, scalar(color), font.thickness, cv::LINE_AA);
}

void Canvas::verticalText(const std::string& s, Point2d centre, Font font, Rgb color) {
  if (s.empty()) return;
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(s, kFace, font.scale, font.thickness, &baseline);
  cv::Mat mask = cv::Mat::zeros(sz.height + baseline + 4, sz.width + 4, CV_8UC1);
  cv::putText(mask, s, cv::Point(2, 2 + sz.height), kFace, font.scale, cv::Scalar(255),
              font.thickness, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(mask, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Point topLeft(static_cast<int>(std::lround(centre.x - rotated.cols / 2.0)),
                          static_cast<int>(std::lround(centre.y - rotated.rows / 2.0)));
  blendMask(rotated, topLeft, color, 1.0);
}

}  // namespace vsr::report::detail
