// SPDX-License-Identifier: GPL-2.0-or-later
#include "observer.h"

#include "format.h"

#include "vsrover/transport/topics.h"

namespace vsr::launch {

namespace tr = vsr::transport;

Observer::Observer(const tr::Participant& p, const std::string& ns, const std::string& worldNs)
    : truthTopic_(p, tr::topicName(worldNs, tr::topic::kTruth)),
      statusTopic_(p, tr::topicName(ns, tr::topic::kServoStatus)),
      infoTopic_(p, tr::topicName(ns, tr::topic::kLeftInfo)),
      designationTopic_(p, tr::topicName(ns, tr::topic::kDesignation)),
      truth_(p, truthTopic_, tr::stateQos()),
      status_(p, statusTopic_, tr::stateQos(256)),
      info_(p, infoTopic_, tr::latchedQos()),
      designations_(p, designationTopic_, tr::latchedQos()) {}

void Observer::poll() {
  truth_.take([&](const tr::SimTruthMsg& m, const tr::SampleMeta&) {
    truth = tr::fromMessage(m);
    haveTruth = true;
  });
  status_.take([&](const tr::ServoStatusMsg& m, const tr::SampleMeta&) {
    const robot::ServoStatus s = tr::fromMessage(m);
    if (s.time > lastStamp_) {
      lastStamp_ = s.time;
      if (counting) ++cycles;
    }
    if (s.message != status.message || !haveStatus) {
      events.push_back("t = " + formatFixedOr(s.time, 1, "n/a") + " s [" + s.state + "] " +
                       s.message);
    }
    status = s;
    haveStatus = true;
  });
  info_.take([&](const tr::CameraInfoMsg& m, const tr::SampleMeta&) {
    u0 = m.k[2];
    v0 = m.k[5];
    haveInfo = true;
  });
}

void Observer::designate(const robot::Designation& d) {
  tr::Owned<tr::DesignationMsg> m;
  tr::toMessage(d, m);
  designations_.write(*m);
}

bool Observer::servoListening() const {
  return designations_.matched().current > 0;
}

}  // namespace vsr::launch
