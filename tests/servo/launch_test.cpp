// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-launch as a user runs it: the paper's 8.5 m scenario (ledge_8m) across five processes to
// arrival, in lockstep time; and the teardown, by pid, when a process fails and on SIGINT.
#include <cerrno>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "harness.h"
#include "scenario_calibration.h"

namespace vsr::servotest {
namespace {

using ddstest::Clock;
using ddstest::since;
using ddstest::slurp;
using simtest::calibrationFor;
using simtest::scenarioFile;
namespace fs = std::filesystem;

fs::path outDir(const std::string& name) {
  fs::path p = ddstest::logDir() / name;
  fs::remove_all(p);
  return p;
}

bool alive(int pid) {
  return ::kill(pid, 0) == 0 || errno != ESRCH;
}

// "started vsr-world (pid 123)" lines of the launcher's log.
std::map<std::string, int> startedPids(const std::string& log) {
  std::map<std::string, int> pids;
  std::size_t at = 0;
  const std::string key = "started ";
  while ((at = log.find(key, at)) != std::string::npos) {
    at += key.size();
    const std::size_t space = log.find(' ', at);
    const std::size_t pid = log.find("(pid ", space);
    if (space == std::string::npos || pid == std::string::npos) break;
    pids[log.substr(at, space - at)] = std::stoi(log.substr(pid + 5));
  }
  return pids;
}

const fs::path& sharedCalibration() {
  static const fs::path file = [] {
    const sim::Scenario s = sim::loadScenario(scenarioFile("ledge_8m.yaml"));
    fs::path f = ddstest::logDir() / "calibration.yaml";
    calibrationFor(s).save(f);
    return f;
  }();
  return file;
}

const std::vector<std::string> kPrograms{"vsr-world", "vsr-drive", "vsr-pantilt", "vsr-camera",
                                         "vsr-servo"};

TEST(Launch, PaperScenarioArrivesAcrossProcesses) {
  const fs::path out = outDir("launch_arrival");
  // vsr-launch calibrates the scenario's cameras itself here, as a user's run does. The world
  // waits up to 2 s for each answer (default 0.2 s), so that a loaded machine or a sanitizer
  // build slows the loop down instead of skipping cycles.
  ddstest::Process launch("vsr-launch", VSR_LAUNCH_EXE,
                          {scenarioFile("ledge_8m.yaml"), "-o", out.string(), "-q", "--check",
                           "--timeout", "400", "--lockstep-timeout", "2"});
  const std::optional<int> code = launch.wait(480.0);
  ASSERT_TRUE(code.has_value()) << "vsr-launch did not finish in 480 s";
  EXPECT_EQ(*code, 0) << launch.stdoutText();
  std::printf("%s\n", launch.stdoutText().c_str());

  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(s["reached"].get<bool>());
  EXPECT_TRUE(s["arrived"].get<bool>());
  EXPECT_FALSE(s["failed"].get<bool>());
  EXPECT_EQ(s["final_state"], "arrived");
  EXPECT_LT(s["final_true_range_m"].get<double>(), 2.0);
  EXPECT_GT(s["final_true_range_m"].get<double>(), 1.5);
  // The paper's 8.5 m: the ledge starts 10.5 m away and the rover stops 2 m short.
  EXPECT_NEAR(s["distance_driven_m"].get<double>(), 8.5, 0.6);
  EXPECT_LT(s["fixation_error_px"].get<double>(), 15.0);
  EXPECT_LT(s["tracking_error_px"].get<double>(), 10.0);
  // Lockstep: one control cycle per frame period of simulated time, none skipped.
  const double simTime = s["sim_time_s"].get<double>();
  EXPECT_GT(simTime, 100.0);
  EXPECT_GE(s["cycles"].get<double>(), 0.95 * simTime / 0.1);
  EXPECT_GT(s["loop_rate_hz"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(out / "calibration.yaml"));
  // Every process ran, logged in its own file and exited 0 at the teardown.
  ASSERT_EQ(s["processes"].size(), kPrograms.size());
  for (const auto& p : s["processes"]) {
    const std::string name = p["name"];
    EXPECT_EQ(p["exit_code"].get<int>(), 0) << name;
    const fs::path log = p["log"].get<std::string>();
    EXPECT_EQ(log.filename().string(), name + ".log");
    EXPECT_NE(slurp(log).find("[" + name + "]"), std::string::npos) << log;
    EXPECT_FALSE(alive(p["pid"].get<int>())) << name;
  }
  EXPECT_NE(slurp(out / "logs" / "vsr-servo.log").find("approaching -> arrived"),
            std::string::npos);
}

// Starts vsr-launch without a designation and waits until vsr-servo is up; the pids by name.
std::map<std::string, int> startIdleSet(ddstest::Process& launch, const fs::path& out) {
  std::map<std::string, int> pids;
  const bool up = ddstest::eventually(
      [&] {
        pids = startedPids(launch.stderrText());
        return pids.size() == kPrograms.size() &&
               slurp(out / "logs" / "vsr-servo.log").find("servo ready") != std::string::npos;
      },
      90.0);
  EXPECT_TRUE(up) << launch.stderrText();
  return pids;
}

TEST(Launch, TearsEverythingDownWhenAProcessFails) {
  const fs::path out = outDir("launch_failure");
  ddstest::Process launch("vsr-launch", VSR_LAUNCH_EXE,
                          {scenarioFile("ledge_8m.yaml"), "-o", out.string(), "-q",
                           "--no-designate", "--calib", sharedCalibration().string()});
  std::map<std::string, int> pids = startIdleSet(launch, out);
  ASSERT_EQ(pids.size(), kPrograms.size());
  ASSERT_EQ(::kill(pids["vsr-pantilt"], SIGKILL), 0);
  const auto killed = Clock::now();
  const std::optional<int> code = launch.wait(30.0);
  ASSERT_TRUE(code.has_value()) << "vsr-launch did not end after vsr-pantilt was killed";
  std::printf("vsr-pantilt killed: vsr-launch tore the set down and exited in %.2f s\n",
              since(killed));
  EXPECT_EQ(*code, 1);
  for (const auto& [name, pid] : pids) EXPECT_FALSE(alive(pid)) << name << " pid " << pid;
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(s["failed"].get<bool>());
  const std::string why = s["end_reason"];
  EXPECT_NE(why.find("vsr-pantilt"), std::string::npos) << why;
  EXPECT_NE(why.find("code 137"), std::string::npos) << why;  // 128 + SIGKILL
  for (const auto& p : s["processes"]) {
    if (p["name"] != "vsr-pantilt") {
      EXPECT_EQ(p["exit_code"].get<int>(), 0) << p["name"];
    }
  }
}

TEST(Launch, SigintEndsEverything) {
  const fs::path out = outDir("launch_sigint");
  ddstest::Process launch("vsr-launch", VSR_LAUNCH_EXE,
                          {scenarioFile("ledge_8m.yaml"), "-o", out.string(), "-q",
                           "--no-designate", "--calib", sharedCalibration().string()});
  std::map<std::string, int> pids = startIdleSet(launch, out);
  ASSERT_EQ(pids.size(), kPrograms.size());
  ASSERT_EQ(::kill(launch.pid(), SIGINT), 0);
  const std::optional<int> code = launch.wait(30.0);
  ASSERT_TRUE(code.has_value()) << "vsr-launch did not end on SIGINT";
  EXPECT_EQ(*code, 0) << launch.stderrText();
  for (const auto& [name, pid] : pids) EXPECT_FALSE(alive(pid)) << name << " pid " << pid;
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_FALSE(s["failed"].get<bool>());
  EXPECT_NE(s["end_reason"].get<std::string>().find("signal 2"), std::string::npos);
  for (const auto& p : s["processes"]) EXPECT_EQ(p["exit_code"].get<int>(), 0) << p["name"];
}

}  // namespace
}  // namespace vsr::servotest
