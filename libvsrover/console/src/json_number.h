// SPDX-License-Identifier: GPL-2.0-or-later
// Numbers in the console's JSON (private to the layer).
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace vsr::console::detail {

/// \p v as JSON, null when it is not finite (JSON has no NaN).
inline nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace vsr::console::detail
