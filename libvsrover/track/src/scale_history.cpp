// SPDX-License-Identifier: GPL-2.0-or-later
#include "scale_history.h"

#include <algorithm>
#include <cmath>

namespace vsr::detail {

void ScaleHistory::note(double scale, long cycle) {
  if (!history_.empty() && history_.back().first == cycle) history_.pop_back();
  history_.emplace_back(cycle, std::log(scale));
  while (!history_.empty() && (history_.front().first < cycle - 12 || history_.size() > 10)) {
    history_.pop_front();
  }
  if (history_.size() < 3 || history_.back().first - history_.front().first < 3) return;
  double n = 0.0;
  double sx = 0.0;
  double sy = 0.0;
  double sxx = 0.0;
  double sxy = 0.0;
  for (const auto& [c, ls] : history_) {
    const auto x = static_cast<double>(c);
    n += 1.0;
    sx += x;
    sy += ls;
    sxx += x * x;
    sxy += x * ls;
  }
  const double d = n * sxx - sx * sx;
  if (d <= 0.0) return;
  rate_ = std::clamp(std::exp((n * sxy - sx * sy) / d), 0.9, 1.1);
}

void ScaleHistory::reset() {
  history_.clear();
  rate_ = 1.0;
}

}  // namespace vsr::detail
