// SPDX-License-Identifier: GPL-2.0-or-later
#include "command_gate.h"

#include <utility>

#include "check.h"

#include "vsrover/transport/messages.h"

namespace vsr::transport::detail {

CommandGate::CommandGate(const ReaderBase& reader, EventHandler events, std::string qosRequirement,
                         FutureWording futureWording)
    : reader_(reader),
      events_(std::move(events)),
      qosRequirement_(std::move(qosRequirement)),
      futureWording_(futureWording) {
  reader_.enableStatusEvents();
}

void CommandGate::attach(WaitSet& waitset) const {
  waitset.attach(reader_.dataCondition());
  waitset.attach(reader_.handle());
}

void CommandGate::event(EventLevel level, const std::string& message) const {
  if (events_) events_(level, message);
}

void CommandGate::watchWriters(const std::function<void(WriterLoss loss, int count)>& lost) {
  const MatchedStatus m = reader_.matched();
  if (m.current < matchedWriters_ && (m.last == activeWriter_ || m.current == 0)) {
    lost(WriterLoss::kGone, m.current);
  }
  matchedWriters_ = m.current;
  const LivelinessStatus l = reader_.liveliness();
  if ((l.alive < aliveWriters_ || l.notAliveChange > 0) &&
      (l.last == activeWriter_ || l.alive == 0)) {
    lost(WriterLoss::kNotAlive, l.alive);
  }
  aliveWriters_ = l.alive;
  const DeadlineStatus d = reader_.deadlineMissed();
  if (d.total > deadlineMisses_) lost(WriterLoss::kDeadlineMissed, d.total);
  deadlineMisses_ = d.total;
  const IncompatibleQosStatus q = reader_.incompatibleQos();
  if (q.total > incompatibleSeen_) {
    event(EventLevel::kWarning, "a writer on " + topic() + " offers incompatible QoS (" +
                                    q.policyName() + "): " + qosRequirement_);
  }
  incompatibleSeen_ = q.total;
}

bool CommandGate::admit(const SampleMeta& meta, double maxCommandAge, dds_time_t stopTime,
                        const std::function<std::string(double beforeStop)>& staleDetail) {
  const double age = toSeconds(dds_time() - meta.sourceTimestamp);
  if (maxCommandAge > 0.0 && (age > maxCommandAge || age < -maxCommandAge)) {
    const std::string limit = " s old (max_command_age " + formatNumber(maxCommandAge) + " s)";
    if (age > 0.0) {
      drop("late sample on " + topic() + ": " + formatNumber(age) + limit);
    } else if (futureWording_ == FutureWording::kStampedAhead) {
      drop("sample on " + topic() + " stamped " + formatNumber(-age) + " s in the future");
    } else {
      drop("future-stamped sample on " + topic() + ": " + formatNumber(age) + limit);
    }
    return false;
  }
  const auto previous = lastSource_.find(meta.publication);
  if (previous != lastSource_.end() && meta.sourceTimestamp <= previous->second) {
    drop("duplicate or out-of-order sample on " + topic() +
         " (source timestamp not newer than the previous one from the same writer)");
    return false;
  }
  lastSource_[meta.publication] = meta.sourceTimestamp;
  if (meta.sourceTimestamp < stopTime) {
    drop("stale sample on " + topic() + ": " +
         staleDetail(toSeconds(stopTime - meta.sourceTimestamp)));
    return false;
  }
  return true;
}

void CommandGate::accept(const SampleMeta& meta) {
  ++accepted_;
  activeWriter_ = meta.publication;
}

void CommandGate::reject(const std::string& why) {
  ++rejected_;
  lastRejection_ = why;
  event(EventLevel::kWarning, "rejected command on " + topic() + ": " + why);
}

void CommandGate::drop(const std::string& why) {
  ++dropped_;
  lastRejection_ = why;
  event(EventLevel::kWarning, "dropped " + why);
}

}  // namespace vsr::transport::detail
