// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: the scale rate the tracker predicts with, fitted to its recent scale
// measurements.
#pragma once

#include <deque>
#include <utility>

namespace vsr::detail {

// Recent scale measurements (anchor, bank or refinement) and the scale rate per cycle fitted to
// them: the least-squares slope of log(scale) over the last 12 cycles (at most 10 measurements),
// so that one noisy measurement does not set the rate.
class ScaleHistory {
 public:
  // A scale measured at `cycle`; replaces an earlier measurement of the same cycle. The rate
  // changes once the measurements span 3 cycles or more (3 measurements at least), within
  // [0.9, 1.1].
  void note(double scale, long cycle);
  // Forgets the measurements; the rate is 1 again.
  void reset();
  // Scale factor per cycle (1: constant scale).
  [[nodiscard]] double rate() const { return rate_; }

 private:
  std::deque<std::pair<long, double>> history_;  // (cycle, log scale)
  double rate_ = 1.0;
};

}  // namespace vsr::detail
