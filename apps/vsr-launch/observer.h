// SPDX-License-Identifier: GPL-2.0-or-later
// What the launcher watches over DDS: the world's truth, the servo's status (counting its
// cycles and collecting its messages as they change), the left camera's info; and the
// designations it sends, as the operator's clicks.
#pragma once

#include <string>
#include <vector>

#include "vsrover/robot/operator.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/servo_messages.h"

namespace vsr::launch {

class Observer {
 public:
  /// Reads the rover's topics in \p ns and the world's truth in \p worldNs.
  Observer(const transport::Participant& p, const std::string& ns, const std::string& worldNs);

  /// Takes what arrived.
  void poll();
  /// Writes a designation (latched: a servo that starts later still gets it).
  void designate(const robot::Designation& d);
  /// Whether a servo reads the designations.
  [[nodiscard]] bool servoListening() const;

  transport::SimTruth truth;        ///< The latest truth.
  bool haveTruth = false;           ///< Whether one came.
  robot::ServoStatus status;        ///< The latest servo status.
  bool haveStatus = false;          ///< Whether one came.
  bool counting = false;            ///< Count cycles (from the designation on).
  long cycles = 0;                  ///< Statuses with a new frame stamp while counting.
  std::vector<std::string> events;  ///< "t = T s [state] message" as the message changed.
  double u0 = 0.0, v0 = 0.0;        ///< The left camera's principal point.
  bool haveInfo = false;            ///< Whether the camera info came.

 private:
  transport::Topic<transport::SimTruthMsg> truthTopic_;
  transport::Topic<transport::ServoStatusMsg> statusTopic_;
  transport::Topic<transport::CameraInfoMsg> infoTopic_;
  transport::Topic<transport::DesignationMsg> designationTopic_;
  transport::Reader<transport::SimTruthMsg> truth_;
  transport::Reader<transport::ServoStatusMsg> status_;
  transport::Reader<transport::CameraInfoMsg> info_;
  transport::Writer<transport::DesignationMsg> designations_;
  double lastStamp_ = -1e300;
};

}  // namespace vsr::launch
