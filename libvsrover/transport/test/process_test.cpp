// SPDX-License-Identifier: GPL-2.0-or-later
// Child processes: posix_spawn, exit codes, kill by pid, redirection, environment.
#include "vsrover/transport/process.h"

#include <csignal>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/process.h"

namespace vsr::transport {
namespace {

TEST(Subprocess, ExitCodeRedirectAndEnvironment) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vsr_process_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  SpawnOptions o;
  o.args = {"-c", "echo \"$VSR_X\"; echo err >&2; exit 3"};
  o.env = {{"VSR_X", "hello"}};
  o.stdoutFile = dir / "out.txt";
  o.stderrFile = dir / "err.txt";
  Subprocess p = Subprocess::spawn("/bin/sh", o);
  EXPECT_GT(p.pid(), 0);
  EXPECT_EQ(p.wait(10.0), 3);
  EXPECT_EQ(vsr::test::readFile(dir / "out.txt"), "hello\n");
  EXPECT_EQ(vsr::test::readFile(dir / "err.txt"), "err\n");
  std::filesystem::remove_all(dir);
}

TEST(Subprocess, KillByPidAndTerminate) {
  SpawnOptions o;
  o.args = {"60"};
  Subprocess p = Subprocess::spawn("/bin/sleep", o);
  EXPECT_TRUE(p.running());
  EXPECT_FALSE(p.wait(0.05));
  p.signal(SIGKILL);
  EXPECT_EQ(p.wait(5.0), 128 + SIGKILL);
  EXPECT_FALSE(p.running());
  Subprocess q = Subprocess::spawn("/bin/sleep", o);
  EXPECT_EQ(q.terminate(5.0), 128 + SIGTERM);
}

TEST(Subprocess, MissingProgramIsAnIoError) {
  try {
    (void)Subprocess::spawn("/nonexistent/vsr-nothing");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/vsr-nothing"), std::string::npos);
  }
}

}  // namespace
}  // namespace vsr::transport
