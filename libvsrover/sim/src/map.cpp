// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/report/overlay.h"

namespace vsr::sim {
namespace {

// Fills triangle (a, b, c) (map pixels) with colour \p rgb.
void fillTriangle(report::RgbImage& img, Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d c,
                  report::Rgb rgb) {
  const double minY = std::max(0.0, std::floor(std::min({a.y(), b.y(), c.y()})));
  const double maxY = std::min(img.height() - 1.0, std::ceil(std::max({a.y(), b.y(), c.y()})));
  const double minX = std::max(0.0, std::floor(std::min({a.x(), b.x(), c.x()})));
  const double maxX = std::min(img.width() - 1.0, std::ceil(std::max({a.x(), b.x(), c.x()})));
  const auto edge = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, double x, double y) {
    return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
  };
  const double area = edge(a, b, c.x(), c.y());
  if (std::abs(area) < 1e-12) return;
  for (int y = static_cast<int>(minY); y <= static_cast<int>(maxY); ++y) {
    for (int x = static_cast<int>(minX); x <= static_cast<int>(maxX); ++x) {
      const double w0 = edge(b, c, x, y) / area;
      const double w1 = edge(c, a, x, y) / area;
      const double w2 = edge(a, b, x, y) / area;
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) img(x, y) = rgb;
    }
  }
}

}  // namespace

void MapOptions::validate() const {
  if (maxSide < 100 || maxSide > 4000) {
    throw InvalidArgument("map size " + std::to_string(maxSide) + " px must be in [100, 4000]");
  }
  if (!(margin >= 0.0))
    throw InvalidArgument("map margin " + std::to_string(margin) + " m must be >= 0");
}

report::RgbImage renderMap(const World& world, const std::vector<Eigen::Vector2d>& path,
                           const ChassisState& start, const ChassisState& end,
                           const DriveOptions& drive, const Eigen::Vector3d& target,
                           int targetFeature, const MapOptions& options) {
  options.validate();
  const Terrain& ter = world.terrain();
  const TerrainOptions& to = ter.options();
  double x0 = to.originX;
  double y0 = to.originY;
  double x1 = to.originX + to.sizeX;
  double y1 = to.originY + to.sizeY;
  if (!options.wholeTerrain) {
    double ax = target.x();
    double bx = target.x();
    double ay = target.y();
    double by = target.y();
    const auto grow = [&](double x, double y) {
      ax = std::min(ax, x);
      bx = std::max(bx, x);
      ay = std::min(ay, y);
      by = std::max(by, y);
    };
    for (const Eigen::Vector2d& p : path) grow(p.x(), p.y());
    grow(start.x, start.y);
    for (const Feature& f : world.features()) {
      const Mesh& m = f.mesh();
      grow(m.centre.x() - m.radius, m.centre.y() - m.radius);
      grow(m.centre.x() + m.radius, m.centre.y() + m.radius);
    }
    x0 = std::max(x0, ax - options.margin);
    x1 = std::min(x1, bx + options.margin);
    y0 = std::max(y0, ay - options.margin);
    y1 = std::min(y1, by + options.margin);
  }
  const double scale = options.maxSide / std::max(x1 - x0, y1 - y0);  // pixels per metre
  const int W = std::max(50, static_cast<int>(std::lround((x1 - x0) * scale)));
  const int H = std::max(50, static_cast<int>(std::lround((y1 - y0) * scale)));
  // North (+y) up: row 0 is y1.
  const auto toPx = [&](double x, double y) {
    return Eigen::Vector2d((x - x0) * scale, (y1 - y) * scale);
  };

  report::RgbImage img(W, H);
  const Eigen::Vector3d sun = world.spec().light.sunDirection();
  const double zmin = ter.minHeight();
  const double zspan = std::max(0.5, ter.maxHeight() - zmin);
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      const double x = x0 + (c + 0.5) / scale;
      const double y = y1 - (r + 0.5) / scale;
      const double shade = 0.45 + 0.55 * std::max(0.0, ter.baseNormal(x, y).dot(sun));
      const double h = (ter.baseHeight(x, y) - zmin) / zspan;  // tint: low brown, high light
      const double rock = ter.rockHeight(x, y) > 0.0 ? 0.7 : 1.0;
      const double v = shade * rock;
      img(c, r) =
          report::Rgb{static_cast<std::uint8_t>(std::clamp(v * (170 + 60 * h), 0.0, 255.0)),
                      static_cast<std::uint8_t>(std::clamp(v * (150 + 60 * h), 0.0, 255.0)),
                      static_cast<std::uint8_t>(std::clamp(v * (120 + 60 * h), 0.0, 255.0))};
    }
  }
  // The target last, so it shows on top of what stands around it (a bumper before its truck).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < world.features().size(); ++i) {
    if (static_cast<int>(i) != targetFeature) order.push_back(i);
  }
  if (targetFeature >= 0 && targetFeature < static_cast<int>(world.features().size())) {
    order.push_back(static_cast<std::size_t>(targetFeature));
  }
  for (const std::size_t i : order) {
    const Feature& f = world.features()[i];
    const report::Rgb col = static_cast<int>(i) == targetFeature ? report::colors::kRed
                            : f.spec().distractor                ? report::colors::kYellow
                                                                 : report::Rgb{90, 90, 110};
    const Mesh& m = f.mesh();
    for (std::size_t k = 0; k + 2 < m.indices.size(); k += 3) {
      const MeshVertex& a = m.vertices[m.indices[k]];
      const MeshVertex& b = m.vertices[m.indices[k + 1]];
      const MeshVertex& c = m.vertices[m.indices[k + 2]];
      fillTriangle(img, toPx(a.x, a.y), toPx(b.x, b.y), toPx(c.x, c.y), col);
    }
  }
  report::Overlay ov(img, 1);
  const auto pt = [&](double x, double y) {
    const Eigen::Vector2d p = toPx(x, y);
    return Point2d{p.x() - 0.5, p.y() - 0.5};
  };
  const auto footprint = [&](const ChassisState& s, report::Rgb col) {
    const double hl = drive.axleSpacing + drive.wheelRadius;
    const double hw = drive.track / 2 + 0.1;
    std::vector<Point2d> corners;
    for (const auto& [a, b] :
         {std::pair{hl, hw}, std::pair{hl, -hw}, std::pair{-hl, -hw}, std::pair{-hl, hw}}) {
      corners.push_back(pt(s.x + a * std::cos(s.yaw) - b * std::sin(s.yaw),
                           s.y + a * std::sin(s.yaw) + b * std::cos(s.yaw)));
    }
    ov.polyline(corners, col, true, 2);
    ov.polyline(
        {pt(s.x, s.y), pt(s.x + hl * 1.3 * std::cos(s.yaw), s.y + hl * 1.3 * std::sin(s.yaw))}, col,
        false, 2);
  };
  std::vector<Point2d> line;
  line.reserve(path.size());
  for (const Eigen::Vector2d& p : path) line.push_back(pt(p.x(), p.y()));
  ov.polyline(line, report::colors::kBlue, false, 2);
  footprint(start, report::colors::kGreen);
  footprint(end, report::colors::kBlue);
  ov.cross(pt(target.x(), target.y()), report::colors::kBlack, 9, 3);
  ov.cross(pt(target.x(), target.y()), report::colors::kWhite, 8, 1);
  // Scale bar: 1 m (or 5 m for big maps).
  const double bar = (x1 - x0) > 30.0 ? 5.0 : 1.0;
  const Point2d b0{10.0, H - 14.0};
  ov.polyline({b0, Point2d{b0.x + bar * scale, b0.y}}, report::colors::kBlack, false, 3);
  ov.text(Point2d{b0.x, b0.y - 18.0}, bar == 5.0 ? "5 m" : "1 m", report::colors::kWhite, 0.45);
  return ov.image();
}

}  // namespace vsr::sim
