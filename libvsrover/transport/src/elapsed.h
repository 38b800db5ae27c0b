// SPDX-License-Identifier: GPL-2.0-or-later
// Private to transport/: the device servers' timers (watchdogs, periods) run on the steady clock.
#pragma once

#include <chrono>

namespace vsr::transport::detail {

/// Seconds from \p t to \p now.
inline double since(std::chrono::steady_clock::time_point t,
                    std::chrono::steady_clock::time_point now) {
  return std::chrono::duration<double>(now - t).count();
}

}  // namespace vsr::transport::detail
