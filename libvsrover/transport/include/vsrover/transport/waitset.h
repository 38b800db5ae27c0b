// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A DDS wait set with its own guard condition, for the single-threaded loops of the device
/// processes: wait until data or a status change arrives, or a timeout passes.
#pragma once

#include <dds/dds.h>

#include "vsrover/transport/entity.h"
#include "vsrover/transport/participant.h"

namespace vsr::transport {

class WaitSet {
 public:
  /// \throws DdsError.
  explicit WaitSet(const Participant& participant);
  /// Attaches a reader's dataCondition(), a reader with status events, or any condition.
  /// \throws DdsError.
  void attach(dds_entity_t entity);
  void detach(dds_entity_t entity);
  /// Waits until an attached condition triggers, wake() is called, or \p timeoutSeconds pass
  /// (clamped to 0 .. 3600). Returns the number of triggered conditions (0: timeout).
  int wait(double timeoutSeconds);
  /// Wakes a wait() in another thread (thread-safe).
  void wake();

 private:
  Entity waitset_;
  Entity guard_;
};

}  // namespace vsr::transport
