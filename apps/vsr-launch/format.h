// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-launch's small helpers: numbers in its JSON, the wall clock, waiting.
#pragma once

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "vsrover/core/format.h"

namespace vsr::launch {

using Clock = std::chrono::steady_clock;

/// Wall-clock seconds since \p t.
inline double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

inline void sleepFor(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

/// \p v as JSON, null when it is not finite.
inline nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace vsr::launch
