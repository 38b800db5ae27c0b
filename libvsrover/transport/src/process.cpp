// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/process.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "vsrover/core/error.h"

extern char** environ;

namespace vsr::transport {
namespace {

int decode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

volatile std::sig_atomic_t gStopSignal = 0;

extern "C" void onStopSignal(int sig) {
  gStopSignal = sig;
}

}  // namespace

Subprocess Subprocess::spawn(const std::filesystem::path& program, const SpawnOptions& options) {
  // Arguments and environment as C arrays that live until posix_spawn returns.
  std::vector<std::string> argStore;
  argStore.push_back(program.string());
  argStore.insert(argStore.end(), options.args.begin(), options.args.end());
  std::vector<char*> argv;
  for (std::string& a : argStore) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> envStore;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string key = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& [k, v] : options.env) replaced = replaced || k == key;
    for (const std::string& k : options.unsetEnv) replaced = replaced || k == key;
    if (!replaced) envStore.push_back(entry);
  }
  for (const auto& [k, v] : options.env) envStore.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (std::string& e : envStore) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  struct Cleanup {
    posix_spawn_file_actions_t* a;
    ~Cleanup() { posix_spawn_file_actions_destroy(a); }
  } cleanup{&actions};
  const std::string out = options.stdoutFile.string();
  const std::string err = options.stderrFile.string();
  if (!out.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (!err.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  pid_t pid = -1;
  const int rc =
      posix_spawn(&pid, argStore[0].c_str(), &actions, nullptr, argv.data(), envp.data());
  if (rc != 0) {
    throw IoError("cannot start '" + program.string() + "': " + std::strerror(rc));
  }
  Subprocess p;
  p.pid_ = pid;
  return p;
}

Subprocess::~Subprocess() {
  if (pid_ > 0 && !exit_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

Subprocess::Subprocess(Subprocess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)), exit_(std::exchange(other.exit_, std::nullopt)) {}

Subprocess& Subprocess::operator=(Subprocess&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0 && !exit_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    pid_ = std::exchange(other.pid_, -1);
    exit_ = std::exchange(other.exit_, std::nullopt);
  }
  return *this;
}

bool Subprocess::running() {
  if (pid_ <= 0 || exit_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    exit_ = decode(status);
    return false;
  }
  return r == 0;
}

void Subprocess::signal(int sig) {
  if (running()) ::kill(pid_, sig);
}

std::optional<int> Subprocess::wait(double timeoutSeconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (running()) {
    if (std::chrono::steady_clock::now() >= end) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return exit_;
}

int Subprocess::terminate(double graceSeconds) {
  signal(SIGTERM);
  if (auto code = wait(graceSeconds)) return *code;
  signal(SIGKILL);
  return wait(10.0).value_or(-1);
}

void installStopSignals() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    return true;
  }();
  (void)installed;
}

bool stopRequested() {
  return gStopSignal != 0;
}

int stopSignal() {
  return static_cast<int>(gStopSignal);
}

std::filesystem::path executableDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::current_path() : exe.parent_path();
}

std::filesystem::path findProgram(const std::filesystem::path& binDir, const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (!binDir.empty()) {
    candidates = {binDir / name, binDir / name / name};
  } else {
    const fs::path dir = executableDir();
    candidates = {dir / name, dir / ".." / name / name};
  }
  for (const fs::path& p : candidates) {
    if (fs::is_regular_file(p)) return fs::weakly_canonical(p);
  }
  std::string where;
  for (const fs::path& p : candidates) where += (where.empty() ? "" : ", ") + p.string();
  throw IoError("program '" + name + "' not found (looked for " + where +
                "); build it or give --bin-dir");
}

}  // namespace vsr::transport
