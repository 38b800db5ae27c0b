// SPDX-License-Identifier: GPL-2.0-or-later
// The launcher's child processes: started in order with their own log files, watched, and
// ended by pid in reverse start order (the controller first).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "launch.h"

#include "vsrover/transport/process.h"

namespace vsr::launch {

class Children {
 public:
  /// Logs go to \p logDir; every child gets the options' --domain and --log-level.
  Children(std::filesystem::path logDir, const LaunchOptions& options);
  /// Tears down what still runs.
  ~Children();
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;

  /// Starts program \p name (found in the options' bin dir) with \p args.
  /// \throws vsr::Exception when it is not found or cannot be started.
  void start(const std::string& name, std::vector<std::string> args);
  /// The first child that ended on its own: "<name> (pid N) exited with code C (log L)".
  std::optional<std::string> ended();
  /// Ends every child that still runs by pid (SIGTERM, then SIGKILL after 5 s), the last one
  /// started first, and records every exit code.
  void teardown();
  [[nodiscard]] const std::vector<ProcessRecord>& records() const { return records_; }

 private:
  std::filesystem::path logDir_;
  const LaunchOptions& options_;
  std::vector<ProcessRecord> records_;
  std::vector<transport::Subprocess> procs_;
};

}  // namespace vsr::launch
