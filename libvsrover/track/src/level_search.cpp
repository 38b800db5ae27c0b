// SPDX-License-Identifier: GPL-2.0-or-later
#include "level_search.h"

#include <algorithm>
#include <cmath>

namespace vsr::detail {

double distance(Point2d a, Point2d b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

int LevelSearch::windowRadius(int misses) const {
  if (options_.search.radius == 0) return kWholeImage;
  return options_.search.radius + options_.search.growPerMiss * misses;
}

Sighting LevelSearch::coarse(const SignTemplate& t, Point2d c, int radius) {
  Sighting s;
  const SignImage& img = levels_.coarse.signs;
  const Rect valid = Correlator::validAnchors(t, img);
  std::optional<Rect> window;
  if (radius != kWholeImage) {
    const Point2d q = img.fromSource(c);
    const int qx = static_cast<int>(std::lround(q.x));
    const int qy = static_cast<int>(std::lround(q.y));
    const Rect w = Rect{qx - radius, qy - radius, 2 * radius + 1, 2 * radius + 1}.intersect(valid);
    if (w.empty()) return s;
    window = w;
  }
  Match m = correlator_.search(t, img, searchOptions(window));
  if (radius > 1) preferNear(m, img.fromSource(c));  // a window (kWholeImage is negative)
  s.searched = true;
  s.pos = img.toSource(m.position);
  s.score = m.normalizedScore();
  s.ratio = m.ratio();
  s.whole = radius == kWholeImage;
  return s;
}

Sighting LevelSearch::foveal(const SignTemplate& t, Point2d c, int radius) {
  Sighting s;
  const SignImage& img = levels_.foveal.signs;
  const Rect& win = levels_.foveal.window;
  const Rect valid = Correlator::validAnchors(t, img);
  const Point2d q = img.fromSource({c.x - win.x, c.y - win.y});
  const int qx = static_cast<int>(std::lround(q.x));
  const int qy = static_cast<int>(std::lround(q.y));
  const Rect w = Rect{qx - radius, qy - radius, 2 * radius + 1, 2 * radius + 1}.intersect(valid);
  if (w.empty()) return s;
  Match m = correlator_.search(t, img, searchOptions(w));
  if (radius > 1) preferNear(m, q);
  s.searched = true;
  const Point2d p = img.toSource(m.position);
  s.pos = Point2d{p.x + win.x, p.y + win.y};
  s.score = m.normalizedScore();
  s.ratio = m.ratio();
  return s;
}

bool LevelSearch::acceptNormal(const Sighting& s) const {
  return s.searched && s.score >= options_.accept.minScore;
}

bool LevelSearch::acceptStrict(const Sighting& s) const {
  return s.searched && s.score >= options_.accept.reacquireScore &&
         s.ratio <= options_.accept.maxRatio;
}

bool LevelSearch::acceptFallback(const Sighting& w, Point2d pred) const {
  const bool nearEnough =
      options_.accept.maxJump <= 0.0 || distance(w.pos, pred) <= options_.accept.maxJump;
  return acceptStrict(w) && nearEnough;
}

bool LevelSearch::acceptFovealNear(const Sighting& f, Point2d coarsePos) const {
  return acceptNormal(f) &&
         distance(f.pos, coarsePos) <= options_.foveal.maxDisagreement * levels_.coarsePixel();
}

bool LevelSearch::acceptFovealAlone(const Sighting& f) const {
  return f.searched && f.score >= options_.accept.reacquireScore;
}

SearchOptions LevelSearch::searchOptions(std::optional<Rect> window) const {
  SearchOptions so;
  so.window = window;
  so.subpixel = options_.subpixel;
  return so;
}

double LevelSearch::subpixel(double left, double centre, double right) const {
  switch (options_.subpixel) {
    case SubpixelMethod::kNone: return 0.0;
    case SubpixelMethod::kParabola: {
      const double d = left - 2.0 * centre + right;
      return d < 0.0 ? 0.5 * (left - right) / d : 0.0;
    }
    case SubpixelMethod::kEquiangular: {
      const double rise = right >= left ? centre - left : centre - right;
      return rise > 0.0 ? 0.5 * (right - left) / rise : 0.0;
    }
  }
  return 0.0;
}

void LevelSearch::preferNear(Match& m, Point2d q) const {
  const double margin = options_.accept.preferNearMargin;
  if (margin <= 0.0) return;
  const CorrelationSurface& sf = correlator_.surface();
  const Rect a = sf.anchors;
  if (std::max(std::abs(m.best.x - q.x), std::abs(m.best.y - q.y)) <= 1.5) return;
  int bx = 0;
  int by = 0;
  int bs = -1;
  for (int y = static_cast<int>(std::ceil(q.y - 1.5)); y <= static_cast<int>(std::floor(q.y + 1.5));
       ++y) {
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
  m.best = Peak{bx, by, bs};
  m.position = Point2d{static_cast<double>(bx), static_cast<double>(by)};
  if (a.contains(bx - 1, by) && a.contains(bx + 1, by)) {
    m.position.x += subpixel(sf.at(bx - 1, by), bs, sf.at(bx + 1, by));
  }
  if (a.contains(bx, by - 1) && a.contains(bx, by + 1)) {
    m.position.y += subpixel(sf.at(bx, by - 1), bs, sf.at(bx, by + 1));
  }
}

}  // namespace vsr::detail
