// SPDX-License-Identifier: GPL-2.0-or-later
// Designation: the checks on the designated point and patch, the templates of both levels, the
// foveal resolution, and the tracker's state afresh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tracker_impl.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/correlate/texture.h"

namespace {

using vsr::Point2d;
using vsr::Rect;

}  // namespace

void vsrSignCorrelationTracker::Impl::designate(const vsr::GrayView& img, Point2d p) {
  initialised = false;
  if (!(std::isfinite(p.x) && std::isfinite(p.y)) || p.x < 0 || p.y < 0 || p.x > img.width() - 1 ||
      p.y > img.height() - 1) {
    throw vsr::SizeError("designated point (" + vsr::formatFixed(p.x, 1) + ", " +
                         vsr::formatFixed(p.y, 1) + ") is outside the " +
                         vsr::toString(img.size()) + " image");
  }
  levels.setUp(img.size());
  imageSize = img.size();
  vsr::detail::Level& coarse = levels.coarse;
  vsr::detail::Level& foveal = levels.foveal;
  levels.processCoarse(img);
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
      throw vsr::SizeError("designated point (" + vsr::formatFixed(p.x, 1) + ", " +
                           vsr::formatFixed(p.y, 1) + ") is too close to the border of the " +
                           vsr::toString(img.size()) + " image for a " + vsr::toString(t) +
                           " template on the " + vsr::toString(coarse.signs.size()) +
                           " sign image: designate inside x " + vsr::formatFixed(lo.x, 1) + ".." +
                           vsr::formatFixed(hi.x, 1) + ", y " + vsr::formatFixed(lo.y, 1) + ".." +
                           vsr::formatFixed(hi.y, 1));
    }
  }
  const double roll0 = rollHint.value_or(0.0);
  levels.captureDesignation(img, p);
  levels.captureSource(coarse, img, p, 1.0, roll0);
  levels.ensureTemplate(coarse, 1.0, roll0);
  const vsr::TextureReport tex = coarse.templ.texture();
  const vsr::TextureVerdict verdict = vsr::assessTexture(tex, options.texture);
  if (!verdict.textured) {
    throw vsr::InvalidArgument("cannot designate (" + vsr::formatFixed(p.x, 1) + ", " +
                               vsr::formatFixed(p.y, 1) + "): " + verdict.reason);
  }
  report = vsr::DesignationReport{};
  report.position = p;
  report.coarseStrongFraction = tex.strongFraction.value_or(1.0);
  report.coarseSignBalance = tex.signBalance;
  report.ambiguity = search.coarse(coarse.templ, p, vsr::detail::kWholeImage).ratio;
  if (foveal.active) {
    // The finest foveal resolution at which the patch has texture (full resolution first; a
    // smooth feature gets a coarser foveal level, still finer than the coarse one).
    std::vector<double> pixels{1.0};
    if (options.foveal.followScale) {
      for (double px = 1.5; px < levels.maxFovealPixel() * 1.05; px *= 1.5) {
        pixels.push_back(std::min(px, levels.maxFovealPixel()));
      }
    }
    foveal.active = false;
    for (double px : pixels) {
      levels.configureFoveal(px);
      if (!levels.prepareFoveal(img, p)) {
        report.fovealReason = "the foveal window does not fit in the image";
        break;
      }
      levels.captureSource(foveal, img, p, 1.0, roll0);
      levels.ensureTemplate(foveal, 1.0, roll0);
      vsr::TextureOptions ft = options.texture;
      ft.minStrongFraction = options.foveal.minStrongFraction;
      const vsr::TextureVerdict fv = vsr::assessTexture(foveal.templ.texture(), ft);
      if (fv.textured) {
        foveal.active = true;
        levels.fovealPixel0 = px;
        report.fovealReason.clear();
        break;
      }
      report.fovealReason = "foveal patch: " + fv.reason;
    }
    report.fovealPixel = levels.fovealPixel;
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
  scales.reset();
  refresher.restart();
  reacquisition.restart(p);
  motionHint = {};
  scaleHinted = true;  // the designation's scale is exact: a first hint is not a takeover
  initialised = true;
}
