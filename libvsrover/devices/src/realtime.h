// SPDX-License-Identifier: GPL-2.0-or-later
// Private to devices/: the clock the adapters stamp their readings with.
#pragma once

#include <chrono>

namespace vsr::devices::detail {

/// The realtime clock, seconds since the epoch: the clock real devices and ROS 2 stamp with, and
/// the one DDS gives each sample's source timestamp, so a reading and its sample agree.
inline double realtimeNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace vsr::devices::detail
