// SPDX-License-Identifier: GPL-2.0-or-later
// Runs a device server's loop (wait on a WaitSet, process) in a thread, as the device programs
// do, so a test can talk to it over DDS from its own thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "vsrover/transport/event.h"
#include "vsrover/transport/waitset.h"

namespace vsr::transport::test {

class Runner {
 public:
  Runner(const Participant& participant, const std::function<void(WaitSet&)>& attach,
         std::function<double()> process)
      : waitset_(participant), process_(std::move(process)) {
    attach(waitset_);
    thread_ = std::thread([this] {
      while (!stop_) {
        const double next = process_();
        waitset_.wait(std::min(next, 0.02));
      }
    });
  }
  ~Runner() { halt(); }
  void halt() {
    stop_ = true;
    waitset_.wake();
    if (thread_.joinable()) thread_.join();
  }

 private:
  WaitSet waitset_;
  std::function<double()> process_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Collects server events (thread-safe).
class Events {
 public:
  EventHandler handler() {
    return [this](EventLevel, const std::string& m) {
      const std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(m);
    };
  }
  [[nodiscard]] bool contains(const std::string& text) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::any_of(messages_.begin(), messages_.end(),
                       [&](const std::string& m) { return m.find(text) != std::string::npos; });
  }
  [[nodiscard]] std::string all() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::string s;
    for (const std::string& m : messages_) s += m + "\n";
    return s;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

/// Polls \p done every 5 ms until it holds or \p timeout seconds pass.
inline bool eventually(const std::function<bool()>& done, double timeout) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace vsr::transport::test
