// SPDX-License-Identifier: GPL-2.0-or-later
// The console's parts (private to the layer): the DDS side, the two delay lines, the view of
// the rover, and the commands' state. console.cpp moves things along the link and answers the
// page; commands.cpp puts commands on the uplink.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "rover_link.h"

#include "vsrover/console/console.h"
#include "vsrover/console/rover_view.h"

namespace vsr::console {

/// A command on the uplink: what the log calls it, and what writes it when it arrives.
struct Uplinked {
  std::string label;
  std::function<void()> send;
};

struct Console::Impl {
  Impl(const transport::Participant& participant, const ConsoleOptions& options);

  /// Puts \p send on the uplink as \p label and logs it. Called with the mutex held.
  CommandReceipt queue(const std::string& label, std::function<void()> send);
  /// A receipt that refuses a command with \p message (nothing queued).
  static CommandReceipt refused(const std::string& message);

  detail::RoverLink link;
  DelayLine<Uplinked> uplink;
  DelayLine<Down> downlink;
  RoverView view;

  mutable std::mutex mutex;  // guards everything here
  std::uint32_t nextId = 1;  // of designations and sequences
  bool emergency = false;
};

}  // namespace vsr::console
