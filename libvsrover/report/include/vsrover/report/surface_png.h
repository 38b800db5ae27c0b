// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Correlation surfaces (vsr::Correlator::surface()) as heatmaps with the peaks marked.
///
/// \code
///   vsr::Match m = correlator.search(templ, image);
///   vsr::report::saveSurface("out/surface.png", correlator.surface(), &m);
/// \endcode
#pragma once

#include <filesystem>

#include "vsrover/correlate/match.h"
#include "vsrover/report/heatmap.h"

namespace vsr::report {

/// Heatmap of \p surface. With \p match, a white cross marks the refined best position
/// ("best <score>/<max>") and an orange one the second peak ("2nd <score>"), when inside the
/// surface. Empty title / value label in \p options get defaults naming the anchors and maxScore.
/// \throws vsr::InvalidArgument for an empty surface or invalid options.
RenderedHeatmap renderSurface(const CorrelationSurface& surface, const Match* match = nullptr,
                              HeatmapOptions options = {});

/// Renders and writes a PNG (vsr::IoError naming the path on failure).
void saveSurface(const std::filesystem::path& path, const CorrelationSurface& surface,
                 const Match* match = nullptr, const HeatmapOptions& options = {});

}  // namespace vsr::report
