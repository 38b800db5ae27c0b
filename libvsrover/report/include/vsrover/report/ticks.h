// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Axis ticks at "nice" numbers: steps of 1, 2 or 5 times a power of ten (linear axes) or
/// decades with 2 and 5 in between (log axes).
#pragma once

#include <string>
#include <vector>

namespace vsr::report {

/// The ticks of one axis and the axis range they were made for.
struct Ticks {
  double lo = 0.0;    ///< Axis start (data units).
  double hi = 1.0;    ///< Axis end (data units), > lo.
  double step = 0.0;  ///< Linear axes: distance between ticks (1, 2 or 5 x 10^k); 0 for log axes.
  std::vector<double> values;       ///< Tick positions, increasing, all inside [lo, hi].
  std::vector<std::string> labels;  ///< One label per value.
};

/// Step of 1, 2 or 5 x 10^k giving about \p targetCount intervals over \p span: the smallest such
/// step with span / step <= targetCount.
/// \throws vsr::InvalidArgument unless span > 0 and finite and targetCount >= 1.
double niceStep(double span, int targetCount);

/// Linear ticks for data in [lo, hi] (lo <= hi, both finite): about \p targetCount intervals.
/// With \p expand the axis range is widened to the enclosing multiples of the step (the first
/// and last tick are the axis ends); otherwise the axis is exactly [lo, hi] and the ticks are the
/// multiples of the step inside it. A zero-width range is widened first (by 10% of |lo|, or by 1
/// around 0).
/// \throws vsr::InvalidArgument for non-finite or reversed bounds or targetCount < 1.
Ticks niceTicks(double lo, double hi, int targetCount = 6, bool expand = true);

/// Log-axis ticks for data in [lo, hi] (0 < lo <= hi): decades (1, 10, 100, ...), with 2 and 5
/// in between when the range spans less than three decades, and every second or fifth decade
/// when it spans many. With \p expand the range is widened to whole decades.
/// \throws vsr::InvalidArgument unless 0 < lo <= hi, both finite.
Ticks logTicks(double lo, double hi, bool expand = true);

/// A tick label with as many decimals as \p step needs ("0.25", "1500", "-3"), scientific
/// notation for very large or very small magnitudes ("1e+06", "2.5e-05"); never "-0".
std::string formatTick(double value, double step);

}  // namespace vsr::report
