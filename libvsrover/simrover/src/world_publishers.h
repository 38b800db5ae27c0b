// SPDX-License-Identifier: GPL-2.0-or-later
// What the world publishes besides its devices: simulated time on <public>/clock, the chassis
// attitude on <public>/imu and the ground truth on <world>/truth (world.h). Best effort: a write
// that finds no buffer loses that sample only, the next one follows within a step.
#pragma once

#include <cstdint>
#include <string_view>

#include "vsrover/sim/simulator.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/servo_messages.h"

namespace vsr::simrover {

/// The ground truth \p t as published; \p frame: the stereo frames rendered so far.
[[nodiscard]] transport::SimTruth toSimTruth(const sim::Truth& t, std::uint64_t frame);

class WorldPublishers {
 public:
  /// \throws transport::DdsError.
  WorldPublishers(const transport::Participant& participant, std::string_view worldNs,
                  std::string_view publicNs);
  /// Publishes the simulated time.
  void clock(double time) const;
  /// Publishes the ground truth \p t and the imu sample it gives (orientation and body rates).
  void truth(const sim::Truth& t, std::uint64_t frame) const;

 private:
  transport::Topic<transport::ClockMsg> clockTopic_;
  transport::Writer<transport::ClockMsg> clock_;
  transport::Topic<transport::ImuMsg> imuTopic_;
  transport::Writer<transport::ImuMsg> imu_;
  transport::Topic<transport::SimTruthMsg> truthTopic_;
  transport::Writer<transport::SimTruthMsg> truth_;
};

}  // namespace vsr::simrover
