// SPDX-License-Identifier: GPL-2.0-or-later
#include "clip.h"

#include <cmath>

namespace vsr::report::detail {

bool clipSegment(Point2d& a, Point2d& b, const Box& box, double* ta, double* tb) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(dx) || !std::isfinite(dy)) {
    return false;
  }
  double t0 = 0.0;
  double t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      if (t > t1) return false;
      if (t > t0) t0 = t;
    } else {
      if (t < t0) return false;
      if (t < t1) t1 = t;
    }
  }
  const Point2d start = a;
  a = Point2d{start.x + t0 * dx, start.y + t0 * dy};
  b = Point2d{start.x + t1 * dx, start.y + t1 * dy};
  if (ta != nullptr) *ta = t0;
  if (tb != nullptr) *tb = t1;
  return true;
}

namespace {

// One Sutherland-Hodgman pass against the half-plane where inside(p) holds; cross() gives the
// point where segment p-q crosses the edge.
template <class Inside, class Cross>
std::vector<Point2d> clipEdge(const std::vector<Point2d>& in, Inside inside, Cross cross) {
  std::vector<Point2d> out;
  if (in.empty()) return out;
  out.reserve(in.size() + 4);
  Point2d prev = in.back();
  bool prevIn = inside(prev);
  for (const Point2d& cur : in) {
    const bool curIn = inside(cur);
    if (curIn != prevIn) out.push_back(cross(prev, cur));
    if (curIn) out.push_back(cur);
    prev = cur;
    prevIn = curIn;
  }
  return out;
}

Point2d atX(Point2d p, Point2d q, double x) {
  const double t = (x - p.x) / (q.x - p.x);
  return Point2d{x, p.y + t * (q.y - p.y)};
}

Point2d atY(Point2d p, Point2d q, double y) {
  const double t = (y - p.y) / (q.y - p.y);
  return Point2d{p.x + t * (q.x - p.x), y};
}

}  // namespace

std::vector<Point2d> clipPolygon(const std::vector<Point2d>& polygon, const Box& box) {
  for (const Point2d& p : polygon) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return {};
  }
  std::vector<Point2d> r = clipEdge(
      polygon, [&](Point2d p) { return p.x >= box.x0; },
      [&](Point2d p, Point2d q) { return atX(p, q, box.x0); });
  r = clipEdge(
      r, [&](Point2d p) { return p.x <= box.x1; },
      [&](Point2d p, Point2d q) { return atX(p, q, box.x1); });
  r = clipEdge(
      r, [&](Point2d p) { return p.y >= box.y0; },
      [&](Point2d p, Point2d q) { return atY(p, q, box.y0); });
  r = clipEdge(
      r, [&](Point2d p) { return p.y <= box.y1; },
      [&](Point2d p, Point2d q) { return atY(p, q, box.y1); });
  return r.size() >= 3 ? r : std::vector<Point2d>{};
}

}  // namespace vsr::report::detail
