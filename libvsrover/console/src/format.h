// SPDX-License-Identifier: GPL-2.0-or-later
// Number formatting shared by the console's files (private to the layer).
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace vsr::console::detail {

/// \p v with \p decimals digits after the point.
inline std::string fixed(double v, int decimals = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

/// \p v as JSON, null when it is not finite (JSON has no NaN).
inline nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace vsr::console::detail
