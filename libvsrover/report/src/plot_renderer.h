// SPDX-License-Identifier: GPL-2.0-or-later
// Private: plot layout (ranges, ticks, margins) and drawing.
#pragma once

#include "canvas.h"

#include "vsrover/report/plot.h"

namespace vsr::report::detail {

/// Ranges, ticks and axis box of \p plot at \p size (throws like Plot::layout()).
PlotLayout computeLayout(const Plot& plot, Size size);

/// Draws \p plot laid out as \p layout onto \p canvas (of layout.size).
void renderPlot(const Plot& plot, const PlotLayout& layout, Canvas& canvas);

}  // namespace vsr::report::detail
