// SPDX-License-Identifier: GPL-2.0-or-later
// Private to transport/: the part of a device server's command intake that DriveServer and
// PanTiltServer share. It watches the writers of one command reader (matched, liveliness,
// deadline and incompatible-QoS statuses), screens each sample before the server looks at its
// content (late or future-stamped against max_command_age, duplicate or out of order per writer,
// written before the server's last stop) and keeps the accepted / rejected / dropped counts and
// the last reason that DriveState and HeadStatus report. What a command means, and what a server
// does when the writer of the command in force is lost, stay with the server.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "vsrover/transport/entity.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/waitset.h"

namespace vsr::transport::detail {

/// How the writer of the command in force was lost (CommandGate::watchWriters).
enum class WriterLoss {
  kGone,            ///< It unmatched, or no writer is matched; the count is the writers left.
  kNotAlive,        ///< It lost liveliness, or none is alive; the count is the writers alive.
  kDeadlineMissed,  ///< The reader's requested deadline was missed; the count is the misses.
};

/// How a future-stamped sample's drop reads. The drive says how far ahead the stamp is ("sample
/// on T stamped 0.5 s in the future"); the head gives the (negative) age against the limit
/// ("future-stamped sample on T: -0.5 s old (max_command_age 0.3 s)").
enum class FutureWording { kStampedAhead, kAge };

class CommandGate {
 public:
  /// \p reader is not owned and must outlive the gate; the gate enables its status events and
  /// reads them (watchWriters). \p events receives the gate's events and the server's own
  /// (event()). \p qosRequirement completes the warning about a writer with incompatible QoS
  /// ("... offers incompatible QoS (DEADLINE): " + it).
  CommandGate(const ReaderBase& reader, EventHandler events, std::string qosRequirement,
              FutureWording futureWording);

  /// Attaches the reader (data and status events) to \p waitset.
  void attach(WaitSet& waitset) const;
  /// Passes one of the server's own events (a stop, a hold) to the handler.
  void event(EventLevel level, const std::string& message) const;

  /// Reads the reader's statuses. For each way the writer of the command in force (the writer
  /// of the last accepted sample) was lost since the last call, in the order gone, not alive,
  /// deadline missed, calls \p lost; then warns once per new incompatible writer. The server
  /// decides whether a loss matters (only while a command is in force).
  void watchWriters(const std::function<void(WriterLoss loss, int count)>& lost);

  /// Whether a sample may be looked at: false (counted, logged, the reason kept) when its source
  /// timestamp is more than \p maxCommandAge (s; 0: no check) old or in the future, not newer
  /// than the previous one from the same writer, or older than \p stopTime (the server's last
  /// stop, realtime ns). \p staleDetail gives the text after "stale sample on T: " from how long
  /// before the stop the sample was written (s).
  bool admit(const SampleMeta& meta, double maxCommandAge, dds_time_t stopTime,
             const std::function<std::string(double beforeStop)>& staleDetail);
  /// The admitted sample is applied: counted; its writer is the one in force from now on.
  void accept(const SampleMeta& meta);
  /// The admitted sample is refused for its content (\p why): counted, logged, kept.
  void reject(const std::string& why);

  /// Copies the counts and the last reason into a server's report (DriveReport,
  /// HeadStatusReport: fields accepted, rejected, dropped, lastRejection).
  template <class Report>
  void countInto(Report& report) const {
    report.accepted = accepted_;
    report.rejected = rejected_;
    report.dropped = dropped_;
    report.lastRejection = lastRejection_;
  }

  [[nodiscard]] std::uint32_t accepted() const { return accepted_; }
  [[nodiscard]] std::uint32_t rejected() const { return rejected_; }
  [[nodiscard]] std::uint32_t dropped() const { return dropped_; }
  [[nodiscard]] const std::string& lastRejection() const { return lastRejection_; }
  /// The topic the gate guards (for the servers' own messages).
  [[nodiscard]] const std::string& topic() const { return reader_.topicName(); }

 private:
  void drop(const std::string& why);

  const ReaderBase& reader_;
  EventHandler events_;
  std::string qosRequirement_;
  FutureWording futureWording_;
  dds_instance_handle_t activeWriter_ = 0;
  std::map<dds_instance_handle_t, dds_time_t> lastSource_;  // per writer
  std::uint32_t accepted_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t dropped_ = 0;
  std::string lastRejection_;
  // Reading a status resets its change counts for every user: the gate keeps its own.
  int matchedWriters_ = 0;
  int aliveWriters_ = 0;
  int deadlineMisses_ = 0;
  int incompatibleSeen_ = 0;
};

}  // namespace vsr::transport::detail
