// SPDX-License-Identifier: GPL-2.0-or-later
#include "rover_link.h"

#include <algorithm>
#include <string>

#include "jpeg.h"

#include "vsrover/transport/parameters.h"
#include "vsrover/transport/sequence_channel.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"

namespace vsr::console::detail {
namespace {

namespace tr = vsr::transport;

// Deep enough that no status or panorama frame is lost between two polls.
tr::QosProfile deep(tr::QosProfile q) {
  q.depth = 256;
  return q;
}

tr::ParameterAnswer toAnswer(const tr::ParameterStatusMsg& m) {
  return tr::ParameterAnswer{m.revision, m.accepted, tr::toString(m.message),
                             tr::toString(m.effective_yaml)};
}

// Where the simulator's truth is: NS/sim unless given.
std::string worldNamespace(const ConsoleOptions& o) {
  if (!o.worldNs.empty()) return o.worldNs;
  return o.ns.empty() ? "sim" : o.ns + "/sim";
}

}  // namespace

// One node's parameter sets and answers.
struct RoverLink::ParameterChannel {
  ParameterChannel(const tr::Participant& p, const std::string& ns, const std::string& node)
      : setTopic(p, tr::parametersTopic(ns, node)),
        statusTopic(p, tr::parameterStatusTopic(ns, node)),
        writer(p, setTopic, tr::latchedQos()),
        reader(p, statusTopic, tr::latchedQos()) {}
  tr::Topic<tr::ParametersMsg> setTopic;
  tr::Topic<tr::ParameterStatusMsg> statusTopic;
  tr::Writer<tr::ParametersMsg> writer;
  tr::Reader<tr::ParameterStatusMsg> reader;
  std::uint32_t seen = 0;     // highest revision answered (rover side, not delayed)
  std::uint32_t written = 0;  // highest revision written
  std::uint32_t send(const std::string& yaml) {
    const std::uint32_t rev = std::max(seen, written) + 1;
    written = rev;
    tr::Owned<tr::ParametersMsg> m;
    m->header.stamp = tr::toTimeMsg(tr::realtimeNow());
    m->revision = rev;
    tr::setString(m->yaml, yaml);
    writer.write(*m);
    return rev;
  }
};

RoverLink::RoverLink(const tr::Participant& p, const ConsoleOptions& o)
    : options_(o),
      clockTopic_(p, tr::topicName(o.ns, tr::topic::kClock)),
      imageTopic_(p, tr::topicName(o.ns, tr::topic::kLeftImage)),
      statusTopic_(p, tr::topicName(o.ns, tr::topic::kServoStatus)),
      truthTopic_(p, tr::topicName(worldNamespace(o), tr::topic::kTruth)),
      designationTopic_(p, tr::topicName(o.ns, tr::topic::kDesignation)),
      reportTopic_(p, tr::topicName(o.ns, tr::topic::kSequenceReport)),
      panoramaTopic_(p, tr::topicName(o.ns, tr::topic::kSequencePanorama)),
      clockReader_(p, clockTopic_, tr::sensorQos()),
      imageReader_(p, imageTopic_, tr::sensorQos()),
      statusReader_(p, statusTopic_, deep(tr::stateQos())),
      truthReader_(p, truthTopic_, tr::stateQos()),
      reportReader_(p, reportTopic_, tr::latchedQos()),
      panoramaReader_(p, panoramaTopic_, deep(tr::stateQos())),
      designationWriter_(p, designationTopic_, tr::latchedQos()),
      head_(p, tr::DdsPanTiltOptions{o.ns, 0.3}),
      wall0_(SteadyClock::now()) {
  const std::string nodes[] = {"servo", "drive", std::string(tr::kSequenceNode)};
  for (const std::string& node : nodes) {
    parameters_.emplace(node, std::make_unique<ParameterChannel>(p, o.ns, node));
  }
}

RoverLink::~RoverLink() = default;

double RoverLink::now() const {
  if (haveClock_) return simNow_;
  return std::chrono::duration<double>(SteadyClock::now() - wall0_).count();
}

void RoverLink::receive(DelayLine<Down>& downlink) {
  clockReader_.take([&](const tr::ClockMsg& m, const tr::SampleMeta&) {
    const double t = tr::toSeconds(m.clock);
    if (!haveClock_ || t > simNow_) simNow_ = t;
    haveClock_ = true;
  });
  const double t = now();
  imageReader_.take([&](const tr::ImageMsg& m, const tr::SampleMeta&) {
    const double stamp = tr::toSeconds(m.header.stamp);
    if (stamp - lastImageIn_ < 1.0 / options_.imageRate - 1e-6) return;
    GrayImage img;
    if (!tr::copyImage(m, img).empty()) return;
    lastImageIn_ = stamp;
    downlink.push(
        t, DownImage{stamp, img.width(), img.height(), encodeJpeg(img, options_.jpegQuality)});
  });
  statusReader_.take([&](const tr::ServoStatusMsg& m, const tr::SampleMeta&) {
    downlink.push(t, tr::fromMessage(m));
  });
  truthReader_.take([&](const tr::SimTruthMsg& m, const tr::SampleMeta&) {
    downlink.push(t, tr::fromMessage(m));
  });
  for (auto& entry : parameters_) {
    const std::string& node = entry.first;
    ParameterChannel& channel = *entry.second;
    channel.reader.take([&](const tr::ParameterStatusMsg& m, const tr::SampleMeta&) {
      const tr::ParameterAnswer a = toAnswer(m);
      channel.seen = std::max(channel.seen, a.revision);
      if (node == "drive" && a.revision == 0) driveStartupYaml_ = a.effectiveYaml;
      downlink.push(t, DownAnswer{node, a});
    });
  }
  reportReader_.take([&](const tr::ParametersMsg& m, const tr::SampleMeta&) {
    downlink.push(t, DownReport{tr::toString(m.yaml)});
  });
  panoramaReader_.take([&](const tr::ImageMsg& m, const tr::SampleMeta&) {
    GrayImage img;
    if (!tr::copyImage(m, img).empty()) return;
    downlink.push(t, DownPanorama{tr::toSeconds(m.header.stamp), tr::toString(m.header.frame_id),
                                  encodeJpeg(img, options_.jpegQuality)});
  });
  const robot::HeadState h = head_.state();
  if (h.time > lastHeadIn_ + 0.1) {
    lastHeadIn_ = h.time;
    downlink.push(t, h);
  }
  if (const std::optional<tr::HeadStatusReport> s = head_.status()) {
    const tr::HeadStatusReport* last = lastHeadStatus_ ? &*lastHeadStatus_ : nullptr;
    const bool refusals = !last || s->rejected != last->rejected || s->dropped != last->dropped ||
                          s->lastRejection != last->lastRejection;
    const bool other =
        last && (s->accepted != last->accepted || s->mode != last->mode ||
                 s->targetPan != last->targetPan || s->targetTilt != last->targetTilt);
    if (refusals || (other && t >= lastHeadStatusIn_ + 0.1)) {
      lastHeadStatus_ = s;
      lastHeadStatusIn_ = t;
      downlink.push(t, *s);
    }
  }
}

void RoverLink::writeDesignation(const robot::Designation& d) {
  tr::Owned<tr::DesignationMsg> m;
  tr::toMessage(d, m);
  designationWriter_.write(*m);
}

std::uint32_t RoverLink::sendParameters(std::string_view node, const std::string& yaml) {
  return parameters_.at(std::string(node))->send(yaml);
}

void RoverLink::commandHead(double pan, double tilt) {
  head_.commandAngles(pan, tilt);
}

std::optional<transport::HeadStatusReport> RoverLink::headStatus() const {
  return head_.status();
}

}  // namespace vsr::console::detail
