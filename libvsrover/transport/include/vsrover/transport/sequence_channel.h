// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The DDS side of on-board command sequences (the executor is vsrover/control/sequence.h; this
/// header knows none of its types). A sequence is uploaded as a parameter set of node
/// `sequence` (rt/NS/vsrover/sequence/parameters, answered on .../parameter_status: accepted or
/// why not, as ParameterServer answers); panorama frames go out as sensor_msgs/Image mono8 on
/// rt/NS/vsrover/sequence/panorama (the frame's label as frame_id), the report as a
/// vsrover_msgs/Parameters (YAML) on rt/NS/vsrover/sequence/report (latched). Existing message
/// types: no new IDL.
///
/// \code
///   SequenceChannel channel(participant, ns, [&](const config::Node& root) {
///     const control::Sequence s = control::parseSequence(root);   // throws to refuse it
///     pending = executor.start(s);
///     return "running: " + executor.describe() + "\n";
///   }, "running: idle\n");
///   ... loop: channel.process(); ... channel.publishFrame(image, stamp, label);
/// \endcode
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "vsrover/core/image.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/participant.h"

namespace vsr::transport {

/// The parameter node that takes uploaded sequences.
inline constexpr std::string_view kSequenceNode = "sequence";

/// The program's side of the sequence topics. Not thread-safe: one loop calls everything.
class SequenceChannel {
 public:
  /// Starts an uploaded sequence: gets the parsed parameter set, throws vsr::Exception to
  /// refuse it (the answer names why), returns the status text for the answer.
  using Start = ParameterServer::Apply;

  /// Subscribes to the uploads and creates the writers; publishes the start-up answer
  /// (revision 0, accepted, \p initialStatus). \throws DdsError, vsr::InvalidArgument
  /// (namespace).
  SequenceChannel(const Participant& participant, std::string_view ns, Start start,
                  const std::string& initialStatus, EventHandler events = {});
  /// A condition to attach to the program's WaitSet.
  [[nodiscard]] dds_entity_t dataCondition() const { return uploads_.dataCondition(); }
  /// Hands waiting uploads to the Start callback; returns how many were handled.
  int process();
  /// Publishes one panorama frame stamped \p stamp (s) with \p label as its frame_id.
  /// \throws DdsError.
  void publishFrame(const GrayImage& image, double stamp, const std::string& label);
  /// Publishes a sequence's report (YAML) stamped \p stamp (s); revisions count from 1.
  /// \throws DdsError.
  void publishReport(const std::string& yaml, double stamp);

 private:
  ParameterServer uploads_;
  Topic<ImageMsg> panoramaTopic_;
  Topic<ParametersMsg> reportTopic_;
  Writer<ImageMsg> panoramaWriter_;
  Writer<ParametersMsg> reportWriter_;
  std::uint32_t reports_ = 0;
};

}  // namespace vsr::transport
