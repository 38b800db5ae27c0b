// SPDX-License-Identifier: GPL-2.0-or-later
// The controller on the simulated rover, in one process: short approaches to the end, the
// roll jolt, and a loss with search and re-acquisition. Every assertion compares with the
// simulator's ground truth.
#include "vsrover/simrover/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/sim_calibration.h"
#include "vsrover_test/short_scenario.h"

namespace vsr::simrover {
namespace {

using S = control::SupervisorState;

// One calibration for the suite (the default cameras; the capture takes about a second).
const StereoCalibration& calibration() {
  static const StereoCalibration c = [] {
    const sim::Scenario s = sim::parseScenario(test::shortScenarioYaml(), "short.yaml");
    return calibrateSimCameras(s.sim, s.dataPath, control::ServoOptions{}.range).calibration;
  }();
  return c;
}

RunOptions quiet(const std::string& preset = "default") {
  RunOptions o;
  o.preset = preset;
  o.servo = control::ServoOptions::preset(preset);
  o.calibration = calibration();
  o.progress = false;
  return o;
}

std::vector<S> states(const RunSummary& s) {
  std::vector<S> v;
  for (const control::Transition& t : s.transitions) v.push_back(t.to);
  return v;
}

TEST(ClosedLoop, DefaultPresetReachesAShortLedge) {
  const sim::Scenario scenario = sim::parseScenario(test::shortScenarioYaml(), "short.yaml");
  std::vector<TelemetryRow> rows;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "vsr_closedloop_test_short";
  std::filesystem::remove_all(out);  // what an earlier run left
  RunOptions o = quiet();
  o.out = out;
  const RunSummary s = runClosedLoop(scenario, o, &rows);
  EXPECT_TRUE(s.reached) << s.briefReport();
  EXPECT_TRUE(s.arrived);
  EXPECT_LT(s.finalTrueRange, 2.0);
  EXPECT_GT(s.finalTrueRange, 1.6);  // stopped near the stopping distance, not too early
  EXPECT_LT(s.fixationError128, 3.0);
  EXPECT_NEAR(s.finalEstimatedRange, s.finalTrueRange, 0.1);
  EXPECT_EQ(s.losses, 0);
  // The nominal sequence of states, each with a reason.
  const std::vector<S> expected{S::kDesignated, S::kFixating, S::kApproaching, S::kArrived};
  EXPECT_EQ(states(s), expected);
  for (const control::Transition& t : s.transitions) EXPECT_FALSE(t.reason.empty());
  // It drove about the distance that separated it from the stop.
  EXPECT_NEAR(s.distanceDriven, s.startRange - s.finalTrueRange, 0.6);
  EXPECT_GT(s.meanSpeed, 0.02);
  EXPECT_LT(s.meanSpeed, 0.09);
  // Telemetry: commands within the limits, the base stopped at the end.
  ASSERT_FALSE(rows.empty());
  const control::CommandLimits lim;
  for (const TelemetryRow& r : rows) {
    EXPECT_LE(std::abs(r.vCmd), lim.maxSpeed + 1e-9);
    EXPECT_LE(std::abs(r.wCmd), lim.maxTurnRate + 1e-9);
    EXPECT_LE(std::abs(r.panRateCmd), lim.maxHeadRate + 1e-9);
  }
  EXPECT_EQ(rows.back().vCmd, 0.0);
  EXPECT_NEAR(rows.back().v, 0.0, 1e-6);
  // Gaze: the designated point stays near the image centre while driving (fixation loop).
  double worst = 0.0;
  for (const TelemetryRow& r : rows) {
    if (r.state == "approaching") worst = std::max(worst, r.fixationErrorPx);
  }
  EXPECT_LT(worst, 15.0);
  // Outputs: exactly the files runOutputFiles() lists (what vsr-sim run checks against its
  // inputs), none missing, no other (no temporary file left behind by the atomic writes).
  std::set<std::filesystem::path> written;
  for (const auto& e : std::filesystem::directory_iterator(out)) written.insert(e.path());
  const std::vector<std::filesystem::path> listed = runOutputFiles(o);
  EXPECT_EQ(written, std::set<std::filesystem::path>(listed.begin(), listed.end()));
  for (const char* f :
       {"summary.json", "telemetry.csv", "report.md", "options.yaml", "calibration.yaml",
        "trajectory.png", "correlation.png", "range.png", "image_track.png", "commands.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("reached").get<bool>(), s.reached);
  EXPECT_NEAR(j.at("final_true_range_m").get<double>(), s.finalTrueRange, 1e-9);
  EXPECT_EQ(j.at("transitions").size(), s.transitions.size());
  std::filesystem::remove_all(out);
}

// The paper's failure mode: a rock under the left wheels rolls the mast by about 2 deg. The
// default preset (roll hints from the attitude sensor, feed-forward) keeps the target.
TEST(ClosedLoop, DefaultPresetHoldsTheTargetThroughARollJolt) {
  const sim::Scenario scenario = sim::loadScenario(VSR_SCENARIO_DIR "/roll_jolt.yaml");
  const RunSummary s = runClosedLoop(scenario, quiet());
  EXPECT_GT(s.maxRollDeg, 1.5) << "the rock must jolt the chassis";
  EXPECT_TRUE(s.reached) << s.briefReport();
  EXPECT_EQ(s.losses, 0);
}

// The target disappears for 3 s while the rover drives: the supervisor stops the base in the
// cycle the tracker loses it, searches with the head, re-acquires and drives on to the end.
TEST(ClosedLoop, LossStopsTheBaseSearchesAndReacquires) {
  const sim::Scenario scenario = sim::parseScenario(test::shortScenarioYaml(6.5), "short.yaml");
  RunOptions o = quiet();
  o.hideTargetAt = 25.0;
  o.hideTargetFor = 3.0;
  std::vector<TelemetryRow> rows;
  const RunSummary s = runClosedLoop(scenario, o, &rows);
  ASSERT_GE(s.losses, 1) << s.briefReport();
  EXPECT_GE(s.reacquisitions, 1);
  const std::vector<S> st = states(s);
  const auto lost = std::find(st.begin(), st.end(), S::kLost);
  ASSERT_NE(lost, st.end());
  EXPECT_NE(std::find(lost, st.end(), S::kSearching), st.end());
  EXPECT_NE(std::find(lost, st.end(), S::kReacquired), st.end());
  const control::Transition& tl = s.transitions[static_cast<std::size_t>(lost - st.begin())];
  EXPECT_NE(tl.reason.find("base stopped"), std::string::npos) << tl.reason;
  EXPECT_GE(tl.time, o.hideTargetAt);
  EXPECT_LT(tl.time, o.hideTargetAt + 1.0);
  // From the loss cycle on, no forward command until re-acquired; the base is at rest within
  // a second (latency 0.1 s, deceleration 0.2 m/s^2).
  bool inLoss = false;
  for (const TelemetryRow& r : rows) {
    if (r.state == "lost") inLoss = true;
    if (r.state == "approaching" || r.state == "arrived") inLoss = false;
    if (inLoss) {
      EXPECT_EQ(r.vCmd, 0.0) << "at " << r.time;
      if (r.time > tl.time + 1.0) {
        EXPECT_NEAR(r.v, 0.0, 1e-6) << "at " << r.time;
      }
    }
  }
  ASSERT_EQ(s.lossEvents.size(), static_cast<std::size_t>(s.losses));
  EXPECT_EQ(s.lossEvents[0].cause, "target hidden (drill)");
  EXPECT_TRUE(s.arrived) << s.briefReport();
  EXPECT_LT(s.finalTrueRange, 2.0);
}

TEST(ClosedLoop, ARefusedDesignationAborts) {
  // A designated point on a uniform grey patch has no texture: the tracker refuses it.
  std::string y = test::shortScenarioYaml();
  y.replace(y.find("texture: {file: gravel.png, contrast: 1.2, seed: 3}"),
            std::string("texture: {file: gravel.png, contrast: 1.2, seed: 3}").size(),
            "texture: {procedural: flat, contrast: 0.0}");
  const sim::Scenario scenario = sim::parseScenario(y, "flat.yaml");
  const RunSummary s = runClosedLoop(scenario, quiet());
  EXPECT_FALSE(s.reached);
  EXPECT_EQ(s.finalState, "aborted");
  ASSERT_FALSE(s.transitions.empty());
  EXPECT_NE(s.transitions.back().reason.find("designation refused"), std::string::npos)
      << s.transitions.back().reason;
  EXPECT_EQ(s.distanceDriven, 0.0);
}

}  // namespace
}  // namespace vsr::simrover
