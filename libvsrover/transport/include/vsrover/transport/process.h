// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Child processes and shutdown signals for the programs that run DDS (launchers, tests,
/// benchmarks). Children are started with posix_spawn, never fork: after Cyclone DDS has started
/// its threads, a forked child would inherit locks held by threads that do not exist in it.
/// Children are ended by their process id only.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace vsr::transport {

struct SpawnOptions {
  std::vector<std::string> args;  ///< Arguments after the program name.
  /// Environment variables set (or replaced) in the child; the rest is inherited.
  std::vector<std::pair<std::string, std::string>> env;
  /// Environment variables removed in the child.
  std::vector<std::string> unsetEnv;
  std::filesystem::path stdoutFile;  ///< Redirect stdout here (created/truncated); empty: inherit.
  std::filesystem::path stderrFile;  ///< Redirect stderr here; empty: inherit.
};

/// A running child process. Move-only; the destructor kills (SIGKILL) and reaps a child that is
/// still running.
class Subprocess {
 public:
  /// Starts \p program. \throws vsr::IoError naming the program and the reason.
  static Subprocess spawn(const std::filesystem::path& program, const SpawnOptions& options = {});
  Subprocess() = default;
  ~Subprocess();
  Subprocess(Subprocess&& other) noexcept;
  Subprocess& operator=(Subprocess&& other) noexcept;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  /// Whether it still runs (reaps it if it ended).
  [[nodiscard]] bool running();
  /// Sends \p signal to the child's pid (nothing if it ended).
  void signal(int signal);
  /// Waits up to \p timeoutSeconds for it to end; returns its exit code (128 + signal number
  /// when killed by a signal), or std::nullopt when it still runs.
  std::optional<int> wait(double timeoutSeconds);
  /// SIGTERM, then SIGKILL after \p graceSeconds; returns the exit code.
  int terminate(double graceSeconds = 3.0);
  /// The exit code once it ended.
  [[nodiscard]] std::optional<int> exitCode() const { return exit_; }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_;
};

/// SIGINT and SIGTERM set a flag instead of ending the process (installed on first use;
/// async-signal-safe). Loops poll stopRequested() at least every few tens of milliseconds.
void installStopSignals();
[[nodiscard]] bool stopRequested();
/// The signal that asked to stop (0: none).
[[nodiscard]] int stopSignal();

/// The folder of the running executable (/proc/self/exe).
[[nodiscard]] std::filesystem::path executableDir();

/// Another vsrover program: `binDir/name` or `binDir/name/name` when \p binDir is given, else
/// next to this executable or in the build tree's `../name/name`.
/// \throws vsr::IoError listing the places looked at.
[[nodiscard]] std::filesystem::path findProgram(const std::filesystem::path& binDir,
                                                const std::string& name);

}  // namespace vsr::transport
