// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The communication link between the operator and the rover: an uplink (commands) and a
/// downlink (images, telemetry), each a delay line that holds what enters it for a fixed time.
/// Time is the rover's simulated time (rt/<ns>/clock from vsr-world) when there is one, so that
/// with vsr-world --lockstep a 6-minute delay passes as fast as the processes run; the wall
/// clock otherwise. The delays are what the paper's operators lived with (6 min each way).
#pragma once

#include <cstddef>
#include <deque>
#include <utility>

namespace vsr::console {

/// Delays of the link (simulated seconds).
struct LinkOptions {
  double uplink = 0.0;    ///< Operator -> rover (s, 0 .. 7200). Default 0.
  double downlink = 0.0;  ///< Rover -> operator (s, 0 .. 7200). Default 0.
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
  /// The age a designation may reach on the rover over this link (s), or a negative value when
  /// there is no delay (the servo's own limit then holds). A click is on a frame that is a
  /// downlink old when the operator sees it and an uplink older when the rover gets it: twice
  /// the round trip plus a minute for the operator, at most an hour. The rover stands still
  /// while idle, so the old frame still shows what it sees.
  [[nodiscard]] double designationAgeLimit() const;
};

/// Items in the order they entered, each released once its delay has passed. An item released
/// never comes back; a clock that goes backwards (a restarted world) holds items until it
/// passes their due time again. Not thread-safe.
template <class T>
class DelayLine {
 public:
  /// One item on the line.
  struct Entry {
    double entered = 0.0;  ///< Time it entered the line.
    double due = 0.0;      ///< Time it leaves.
    T item;                ///< What travels.
  };

  /// A line that holds every item for \p delay (s, >= 0).
  explicit DelayLine(double delay = 0.0) : delay_(delay) {}
  /// How long an item stays on the line (s).
  [[nodiscard]] double delay() const { return delay_; }
  /// Adds \p item at time \p now; it leaves at now + delay().
  void push(double now, T item) { q_.push_back(Entry{now, now + delay_, std::move(item)}); }
  /// Calls f(item, entered) for every item due at \p now, oldest first; returns how many.
  template <class F>
  int release(double now, F&& f) {
    int n = 0;
    while (!q_.empty() && q_.front().due <= now) {
      Entry e = std::move(q_.front());
      q_.pop_front();
      f(std::move(e.item), e.entered);
      ++n;
    }
    return n;
  }
  /// Items on the line.
  [[nodiscard]] std::size_t size() const { return q_.size(); }
  /// Whether nothing is on the line.
  [[nodiscard]] bool empty() const { return q_.empty(); }
  /// The items on the line, oldest first.
  [[nodiscard]] const std::deque<Entry>& entries() const { return q_; }

 private:
  double delay_;
  std::deque<Entry> q_;
};

}  // namespace vsr::console
