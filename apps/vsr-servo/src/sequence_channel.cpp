// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_servo/sequence_channel.h"

#include <spdlog/spdlog.h>

#include "vsrover/core/error.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/topics.h"

namespace vsr::servoapp {

namespace tr = vsr::transport;

struct SequenceChannel::Impl {
  Impl(const tr::Participant& p, const std::string& ns, ServoNode& node,
       const robot::Devices& devices)
      : executor(node, devices),
        server(
            p, ns, "sequence",
            [this](const config::Node& root) {
              const Sequence s = parseSequence(root);
              std::optional<tr::Designation> d = executor.start(s);
              if (d) pending = d;
              spdlog::info("sequence {} accepted: {}", s.id,
                           s.release ? "release" : executor.describe());
              return "running: " + executor.describe() + "\n";
            },
            "running: idle\n"),
        panoramaTopic(p, tr::topicName(ns, "vsrover/sequence/panorama")),
        reportTopic(p, tr::topicName(ns, "vsrover/sequence/report")),
        panoramaWriter(p, panoramaTopic, deep()),
        reportWriter(p, reportTopic, tr::latchedQos()) {}

  static tr::QosProfile deep() {
    tr::QosProfile q = tr::stateQos();
    q.depth = 36;
    return q;
  }

  SequenceExecutor executor;
  std::optional<tr::Designation> pending;
  tr::ParameterServer server;
  tr::Topic<tr::ImageMsg> panoramaTopic;
  tr::Topic<tr::ParametersMsg> reportTopic;
  tr::Writer<tr::ImageMsg> panoramaWriter;
  tr::Writer<tr::ParametersMsg> reportWriter;
  std::uint32_t reports = 0;
};

SequenceChannel::SequenceChannel(const tr::Participant& participant, const std::string& ns,
                                 ServoNode& node, const robot::Devices& devices)
    : impl_(std::make_unique<Impl>(participant, ns, node, devices)) {}

SequenceChannel::~SequenceChannel() = default;

std::optional<tr::Designation> SequenceChannel::process() {
  impl_->server.process();
  std::optional<tr::Designation> d;
  d.swap(impl_->pending);
  return d;
}

void SequenceChannel::afterCycle(const control::CycleRecord& record) {
  impl_->executor.afterCycle(record);
  for (const PanoramaFrame& f : impl_->executor.takeFrames()) {
    tr::ImageMsg m{};
    tr::viewImage(m, f.image, f.time, f.label.c_str());
    impl_->panoramaWriter.write(m);
    spdlog::info("{}", f.label);
  }
  if (std::optional<std::string> r = impl_->executor.takeReport()) {
    tr::Owned<tr::ParametersMsg> m;
    m->header.stamp = tr::toTimeMsg(record.frameTime);
    m->revision = ++impl_->reports;
    tr::setString(m->yaml, *r);
    impl_->reportWriter.write(*m);
    spdlog::info("sequence report:\n{}", *r);
  }
}

}  // namespace vsr::servoapp
