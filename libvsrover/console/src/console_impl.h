// SPDX-License-Identifier: GPL-2.0-or-later
// The console's parts (private to the layer): the DDS side, the two delay lines, the view of
// the rover, and the commands' state. console.cpp moves things along the link and answers the
// page; commands.cpp puts commands on the uplink.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "rover_link.h"

#include "vsrover/console/console.h"
#include "vsrover/console/rover_view.h"

namespace vsr::console {

/// A command on the uplink: what the log calls it, its notice (0: none), and what writes it
/// when it arrives (given the notice, called with the mutex held).
struct Uplinked {
  std::string label;
  std::uint64_t notice = 0;
  std::function<void(std::uint64_t notice)> send;
};

struct Console::Impl {
  Impl(const transport::Participant& participant, const ConsoleOptions& options);

  /// Puts \p send on the uplink as \p label, logs it and posts its notice in \p box (none
  /// without one). Called with the mutex held.
  CommandReceipt queue(const std::string& label, std::optional<NoticeBox> box,
                       std::function<void(std::uint64_t notice)> send);
  /// A receipt that refuses a command with \p message (nothing queued), logged and posted as a
  /// refused notice in \p box. Called with the mutex held.
  CommandReceipt refused(NoticeBox box, const std::string& message);
  /// Queues a stop (a cancel designation). Called with the mutex held.
  CommandReceipt queueStop();

  detail::RoverLink link;
  DelayLine<Uplinked> uplink;
  DelayLine<Down> downlink;
  RoverView view;

  mutable std::mutex mutex;  // guards everything here
  std::uint32_t nextId = 1;  // of designations and sequences
  bool emergency = false;
};

}  // namespace vsr::console
