// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/sequence_channel.h"

#include <utility>

#include "vsrover/transport/topics.h"

namespace vsr::transport {

namespace {

// Every frame of the longest panorama (36 angles) stays in the history until the operator's
// reader has it.
constexpr int kPanoramaDepth = 36;

}  // namespace

SequenceChannel::SequenceChannel(const Participant& participant, std::string_view ns, Start start,
                                 const std::string& initialStatus, EventHandler events)
    : uploads_(participant, ns, kSequenceNode, std::move(start), initialStatus, std::move(events)),
      panoramaTopic_(participant, topicName(ns, topic::kSequencePanorama)),
      reportTopic_(participant, topicName(ns, topic::kSequenceReport)),
      panoramaWriter_(participant, panoramaTopic_, stateQos(kPanoramaDepth)),
      reportWriter_(participant, reportTopic_, latchedQos()) {}

int SequenceChannel::process() {
  return uploads_.process();
}

void SequenceChannel::publishFrame(const GrayImage& image, double stamp, const std::string& label) {
  ImageMsg m{};
  viewImage(m, image, stamp, label.c_str());
  panoramaWriter_.write(m);
}

void SequenceChannel::publishReport(const std::string& yaml, double stamp) {
  Owned<ParametersMsg> m;
  m->header.stamp = toTimeMsg(stamp);
  m->revision = ++reports_;
  setString(m->yaml, yaml);
  reportWriter_.write(*m);
}

}  // namespace vsr::transport
