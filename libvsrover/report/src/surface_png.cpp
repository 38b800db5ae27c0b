// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/surface_png.h"

#include "canvas.h"
#include "png_mat.h"

#include "vsrover/core/error.h"

namespace vsr::report {

RenderedHeatmap renderSurface(const CorrelationSurface& surface, const Match* match,
                              HeatmapOptions options) {
  if (surface.scores.empty())
    throw InvalidArgument("renderSurface: the correlation surface is empty");
  const Rect& a = surface.anchors;
  if (surface.scores.width() != a.width || surface.scores.height() != a.height) {
    throw SizeError("renderSurface: scores are " + toString(surface.scores.size()) +
                    " but the anchors " + toString(a));
  }
  if (options.title.empty()) options.title = "correlation surface, anchors " + toString(a);
  if (options.valueLabel.empty()) {
    options.valueLabel = "score (perfect " + std::to_string(surface.maxScore) + ")";
  }
  if (match != nullptr) {
    const Point2d best{match->position.x - a.x, match->position.y - a.y};
    if (a.contains(match->best.x, match->best.y)) {
      options.markers.push_back(HeatmapMarker{
          best, "best " + std::to_string(match->best.score) + "/" + std::to_string(match->maxScore),
          colors::kWhite});
    }
    if (match->second && a.contains(match->second->x, match->second->y)) {
      options.markers.push_back(HeatmapMarker{Point2d{static_cast<double>(match->second->x - a.x),
                                                      static_cast<double>(match->second->y - a.y)},
                                              "2nd " + std::to_string(match->second->score),
                                              colors::kOrange});
    }
  }
  return renderHeatmap(surface.scores, options);
}

void saveSurface(const std::filesystem::path& path, const CorrelationSurface& surface,
                 const Match* match, const HeatmapOptions& options) {
  RenderedHeatmap r = renderSurface(surface, match, options);
  detail::writePng(path, detail::asMat(r.image));
}

}  // namespace vsr::report
