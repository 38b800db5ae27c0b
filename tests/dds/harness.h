// SPDX-License-Identifier: GPL-2.0-or-later
// Helpers of the multi-process DDS tests: a random domain and a namespace per test process,
// vsrover programs started with posix_spawn (logs in a temporary folder, printed when a test
// fails), ended by their process id, and an observer of drive/state.
#pragma once

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "vsrover/transport/drive.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/topics.h"
#include "vsrover_test/wall_clock.h"

namespace vsr::ddstest {

namespace fs = std::filesystem;
using Clock = test::WallClock;
using test::since;
using test::sleepFor;

/// A domain id in 1 .. 230 for this test process.
inline int domain() {
  static const int id = [] {
    std::random_device rd;
    return 1 + static_cast<int>(rd() % 230U);
  }();
  return id;
}

/// A namespace of this test process's own.
inline std::string ns() {
  return "t" + std::to_string(::getpid());
}

inline transport::DomainOptions domainOptions() {
  ::unsetenv("CYCLONEDDS_URI");
  transport::DomainOptions o;
  o.domainId = domain();
  return o;
}

inline fs::path logDir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("vsr_dds_test_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A vsrover program run for a test: --domain and (unless told otherwise) --namespace are added.
class Process {
 public:
  Process(const std::string& name, const fs::path& program, std::vector<std::string> args,
          bool addNamespace = true, std::vector<std::pair<std::string, std::string>> env = {})
      : name_(name) {
    static int counter = 0;
    log_ = logDir() / (name + "_" + std::to_string(++counter) + ".log");
    out_ = logDir() / (name + "_" + std::to_string(counter) + ".out");
    transport::SpawnOptions o;
    o.args = std::move(args);
    o.args.push_back("--domain");
    o.args.push_back(std::to_string(domain()));
    if (addNamespace) {
      o.args.push_back("--namespace");
      o.args.push_back(ns());
    }
    o.env = std::move(env);
    o.stdoutFile = out_;
    o.stderrFile = log_;
    proc_ = transport::Subprocess::spawn(program, o);
  }
  ~Process() {
    // A program ended by SIGTERM exits 0 (a sanitizer report or a crash at shutdown does not).
    if (proc_.running()) {
      EXPECT_EQ(proc_.terminate(5.0), 0) << name_ << " did not exit cleanly on SIGTERM";
    }
    if (::testing::Test::HasFailure()) {
      std::cerr << "---- " << name_ << " (pid " << proc_.pid() << ") stderr:\n"
                << slurp(log_) << "---- stdout:\n"
                << slurp(out_) << "----\n";
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  /// kill -9 by pid, and reap.
  void kill9() {
    proc_.signal(SIGKILL);
    proc_.wait(5.0);
  }
  /// SIGTERM, then SIGKILL; the exit code.
  int terminate() { return proc_.terminate(3.0); }
  bool running() { return proc_.running(); }
  std::optional<int> wait(double t) { return proc_.wait(t); }
  [[nodiscard]] std::string stdoutText() const { return slurp(out_); }
  [[nodiscard]] std::string stderrText() const { return slurp(log_); }
  [[nodiscard]] pid_t pid() const { return proc_.pid(); }

 private:
  std::string name_;
  fs::path log_;
  fs::path out_;
  transport::Subprocess proc_;
};

/// Polls \p done every 2 ms for up to \p timeout seconds.
inline bool eventually(const std::function<bool()>& done, double timeout) {
  const auto start = Clock::now();
  while (since(start) < timeout) {
    if (done()) return true;
    sleepFor(0.002);
  }
  return done();
}

/// Watches drive/state with a deep reader (every state, none overwritten) and no writer on
/// cmd_vel. Times come from the drive's own stamps (the realtime clock for the kinematic
/// backend), so polling delays do not enter the measurements.
class DriveObserver {
 public:
  explicit DriveObserver(const transport::Participant& p, const std::string& nameSpace = ns())
      : topic_(p, transport::topicName(nameSpace, transport::topic::kDriveState)),
        reader_(p, topic_, transport::stateQos(500)) {}
  /// Takes what arrived; returns the latest report.
  const transport::DriveReport& poll() {
    reader_.take([&](const transport::DriveStateMsg& m, const transport::SampleMeta&) {
      const transport::DriveReport r = transport::toDriveReport(m);
      if (r.accepted > latest_.accepted) lastAccepted_ = r.base.time;
      if (seen_ && !latest_.base.stopped && r.base.stopped) stoppedAt_ = r.base.time;
      maxCommandedV_ = std::max(maxCommandedV_, std::abs(r.commandedV));
      latest_ = r;
      seen_ = true;
    });
    return latest_;
  }
  bool waitFor(const std::function<bool(const transport::DriveReport&)>& pred, double timeout) {
    return eventually(
        [&] {
          poll();
          return seen_ && pred(latest_);
        },
        timeout);
  }
  /// Drive's stamp of the state that first counted the last accepted command.
  [[nodiscard]] double lastAccepted() const { return lastAccepted_; }
  /// Drive's stamp of the last moving -> stopped transition.
  [[nodiscard]] double stoppedAt() const { return stoppedAt_; }
  [[nodiscard]] double maxCommandedV() const { return maxCommandedV_; }

 private:
  transport::Topic<transport::DriveStateMsg> topic_;
  transport::Reader<transport::DriveStateMsg> reader_;
  transport::DriveReport latest_;
  bool seen_ = false;
  double lastAccepted_ = 0.0;
  double stoppedAt_ = 0.0;
  double maxCommandedV_ = 0.0;
};

/// The stop reasons that silence produces: the watchdog, the missed deadline, or the writer's
/// lapsed liveliness (manual-by-topic, lease = deadline), whichever Cyclone reports first.
inline bool silenceStop(const std::string& why) {
  return why.find("watchdog") != std::string::npos || why.find("deadline") != std::string::npos ||
         why.find("liveliness") != std::string::npos;
}

}  // namespace vsr::ddstest
