// SPDX-License-Identifier: GPL-2.0-or-later
#include "patch_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "vsrover/core/error.h"

namespace vsr::detail {

void PatchSource::capture(const GrayView& image, const Rect& r, double pixelX, double pixelY,
                          double edgeX, double edgeY) {
  const Rect c = r.intersect(Rect{0, 0, image.width(), image.height()});
  if (c.empty()) {
    throw SizeError("patch " + toString(r) + " does not overlap the " + toString(image.size()) +
                    " image");
  }
  width_ = c.width;
  height_ = c.height;
  pixelX_ = pixelX;
  pixelY_ = pixelY;
  edgeX_ = edgeX + c.x * pixelX;
  edgeY_ = edgeY + c.y * pixelY;
  const auto stride = static_cast<std::size_t>(width_) + 1;
  sums_.assign(stride * static_cast<std::size_t>(height_ + 1), 0);
  pixels_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = image.row(c.y + y) + c.x;
    std::copy(src, src + width_, pixels_.begin() + static_cast<std::ptrdiff_t>(y) * width_);
    std::int64_t rowSum = 0;
    std::int64_t* prev = sums_.data() + static_cast<std::size_t>(y) * stride;
    std::int64_t* cur = prev + stride;
    for (int x = 0; x < width_; ++x) {
      rowSum += src[x];
      cur[x + 1] = prev[x + 1] + rowSum;
    }
  }
}

double PatchSource::integral(double u, double v) const {
  const int i = std::min(static_cast<int>(u), width_ - 1);
  const int j = std::min(static_cast<int>(v), height_ - 1);
  const double fu = u - i;
  const double fv = v - j;
  const auto stride = static_cast<std::size_t>(width_) + 1;
  const std::int64_t* r0 = sums_.data() + static_cast<std::size_t>(j) * stride + i;
  const std::int64_t* r1 = r0 + stride;
  const double top = static_cast<double>(r0[0]) + fu * static_cast<double>(r0[1] - r0[0]);
  const double bottom = static_cast<double>(r1[0]) + fu * static_cast<double>(r1[1] - r1[0]);
  return top + fv * (bottom - top);
}

void PatchSource::clipInterval(double& a, double& b, double n) {
  if (b - a < 1.0) {
    const double m = 0.5 * (a + b);
    a = m - 0.5;
    b = m + 0.5;
  }
  a = std::clamp(a, 0.0, n);
  b = std::clamp(b, 0.0, n);
  if (b - a < 1.0) {  // (mostly) outside: the edge pixel
    if (a >= n - 1.0) {
      a = n - 1.0;
      b = n;
    } else {
      a = 0.0;
      b = 1.0;
    }
  }
}

double PatchSource::bilinear(double u, double v) const {
  u = std::clamp(u, 0.0, static_cast<double>(width_ - 1));
  v = std::clamp(v, 0.0, static_cast<double>(height_ - 1));
  const int i = std::min(static_cast<int>(u), std::max(width_ - 2, 0));
  const int j = std::min(static_cast<int>(v), std::max(height_ - 2, 0));
  const double fu = u - i;
  const double fv = v - j;
  const std::uint8_t* p = pixels_.data() + static_cast<std::ptrdiff_t>(j) * width_ + i;
  const int dx = width_ > 1 ? 1 : 0;
  const std::ptrdiff_t dy = height_ > 1 ? width_ : 0;
  const double top = p[0] + fu * (p[dx] - p[0]);
  const double bottom = p[dy] + fu * (p[dy + dx] - p[dy]);
  return top + fv * (bottom - top);
}

double PatchSource::boxMean(double cx, double cy, double w, double h) const {
  if (w <= pixelX_ && h <= pixelY_) {
    // Box of at most one source pixel: bilinear interpolation between pixel centres.
    return bilinear((cx + 0.5 - edgeX_) / pixelX_ - 0.5, (cy + 0.5 - edgeY_) / pixelY_ - 0.5);
  }
  double ua = (cx + 0.5 - 0.5 * w - edgeX_) / pixelX_;
  double ub = (cx + 0.5 + 0.5 * w - edgeX_) / pixelX_;
  double va = (cy + 0.5 - 0.5 * h - edgeY_) / pixelY_;
  double vb = (cy + 0.5 + 0.5 * h - edgeY_) / pixelY_;
  clipInterval(ua, ub, width_);
  clipInterval(va, vb, height_);
  const double s = integral(ub, vb) - integral(ua, vb) - integral(ub, va) + integral(ua, va);
  return s / ((ub - ua) * (vb - va));
}

bool PatchSource::gridMeans(double cx0, double cy0, double pitchX, double pitchY, int nx, int ny,
                            std::uint8_t* out, std::ptrdiff_t stride) const {
  if (pitchX <= pixelX_ || pitchY <= pixelY_ || nx <= 0 || ny <= 0) return false;
  const double du = pitchX / pixelX_;
  const double dv = pitchY / pixelY_;
  const double u0 = (cx0 + 0.5 - 0.5 * pitchX - edgeX_) / pixelX_;
  const double v0 = (cy0 + 0.5 - 0.5 * pitchY - edgeY_) / pixelY_;
  if (u0 < 0.0 || v0 < 0.0 || u0 + nx * du > width_ || v0 + ny * dv > height_) return false;
  std::vector<double> prev(static_cast<std::size_t>(nx + 1));
  std::vector<double> cur(static_cast<std::size_t>(nx + 1));
  for (int i = 0; i <= nx; ++i) prev[static_cast<std::size_t>(i)] = integral(u0 + i * du, v0);
  const double inv = 1.0 / (du * dv);
  for (int j = 0; j < ny; ++j) {
    const double v = std::min(v0 + (j + 1) * dv, static_cast<double>(height_));
    for (int i = 0; i <= nx; ++i) {
      cur[static_cast<std::size_t>(i)] =
          integral(std::min(u0 + i * du, static_cast<double>(width_)), v);
    }
    std::uint8_t* row = out + j * stride;
    for (int i = 0; i < nx; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double m = (cur[k + 1] - cur[k] - prev[k + 1] + prev[k]) * inv;
      row[i] = static_cast<std::uint8_t>(std::clamp(std::lround(m), 0L, 255L));
    }
    std::swap(prev, cur);
  }
  return true;
}

SignTemplate buildTemplate(const PatchSource& source, Point2d centre, double scale, double rollDeg,
                           const LevelGeometry& g, const SignImage& like, BuildScratch& scratch) {
  const DogOptions& dog = like.info().dog;
  const int m = dog.outer / 2;
  const int pw = g.templateSize.width + 2 * m;
  const int ph = g.templateSize.height + 2 * m;
  scratch.grey.resize(pw, ph);
  const double a = rollDeg * std::numbers::pi / 180.0;
  const double c = std::cos(a) / scale;
  const double s = std::sin(a) / scale;
  const double bw = g.pixelX / scale;
  const double bh = g.pixelY / scale;
  const int ax = m + g.templateSize.width / 2;
  const int ay = m + g.templateSize.height / 2;
  const bool grid = rollDeg == 0.0 && source.gridMeans(centre.x - ax * bw, centre.y - ay * bh, bw,
                                                       bh, pw, ph, scratch.grey.data(), pw);
  for (int j = 0; j < ph && !grid; ++j) {
    const double dy = (j - ay) * g.pixelY;
    std::uint8_t* row = scratch.grey.row(j);
    for (int i = 0; i < pw; ++i) {
      const double dx = (i - ax) * g.pixelX;
      const double sx = centre.x + c * dx - s * dy;
      const double sy = centre.y + s * dx + c * dy;
      const double v = source.boxMean(sx, sy, bw, bh);
      row[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  computeDog(view(scratch.grey), dog, scratch.dog);
  SignTemplate t(g.templateSize, like);
  const auto weakLimit = static_cast<std::int64_t>(
      std::floor(like.info().weakThreshold * static_cast<double>(dog.scale())));
  for (int y = 0; y < g.templateSize.height; ++y) {
    const std::int32_t* d = scratch.dog.row(y + m) + m;
    for (int x = 0; x < g.templateSize.width; ++x) {
      t.setSign(x, y, d[x] > 0);
      if (t.hasWeakMask()) t.setWeak(x, y, std::llabs(d[x]) <= weakLimit);
    }
  }
  return t;
}

Point2d sourceHalfExtent(const LevelGeometry& g, double minScale, double maxRollDeg) {
  // Patch half extent including the DoG margin, plus one pixel for rounding.
  const int m = g.dog.outer / 2;
  const int halfX = g.templateSize.width / 2 + m + 1;  // sign pixels
  const int halfY = g.templateSize.height / 2 + m + 1;
  const double hx = halfX * g.pixelX;
  const double hy = halfY * g.pixelY;
  const double a = std::min(std::abs(maxRollDeg), 90.0) * std::numbers::pi / 180.0;
  const double ex = (std::cos(a) * hx + std::sin(a) * hy) / minScale + g.pixelX / minScale;
  const double ey = (std::sin(a) * hx + std::cos(a) * hy) / minScale + g.pixelY / minScale;
  return {ex, ey};
}

}  // namespace vsr::detail
