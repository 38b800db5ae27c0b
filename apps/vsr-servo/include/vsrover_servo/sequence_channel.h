// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// vsr-servo's DDS side of the on-board command sequences (sequence.h): the `sequence`
/// parameter node that takes them, and the writers of the panorama frames and the report.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vsrover/transport/participant.h"
#include "vsrover_servo/sequence.h"

namespace vsr::servoapp {

class SequenceChannel {
 public:
  /// \throws transport::DdsError, vsr::InvalidArgument (namespace).
  SequenceChannel(const transport::Participant& participant, const std::string& ns, ServoNode& node,
                  const robot::Devices& devices);
  ~SequenceChannel();
  SequenceChannel(const SequenceChannel&) = delete;
  SequenceChannel& operator=(const SequenceChannel&) = delete;
  /// Takes uploaded sequences; returns the designation of a sequence's approach step, to be
  /// handled by the node like any designation.
  std::optional<transport::Designation> process();
  /// After each control cycle: advances the sequence, publishes frames and the report.
  void afterCycle(const control::CycleRecord& record);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsr::servoapp
