// SPDX-License-Identifier: GPL-2.0-or-later
// Wall-clock waits of the tests that drive real threads or processes.
#pragma once

#include <chrono>
#include <thread>

namespace vsr::test {

using WallClock = std::chrono::steady_clock;

/// Sleeps \p s seconds of wall-clock time.
inline void sleepFor(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

/// Wall-clock seconds since \p t.
inline double since(WallClock::time_point t) {
  return std::chrono::duration<double>(WallClock::now() - t).count();
}

}  // namespace vsr::test
