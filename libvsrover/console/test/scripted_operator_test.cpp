// SPDX-License-Identifier: GPL-2.0-or-later
// The scripted operator's table and record of a delayed run (the run itself is
// tests/operator's operator.sequence_delayed, across processes).
#include "vsrover/console/scripted_operator.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::console {
namespace {

using nlohmann::json;

// A trajectory along x at 0.1 m/s, a point every 10 s from t = 30 s, turning to 90 degrees at
// the end.
json trajectory(int points) {
  json t = {
      {"t", json::array()}, {"x", json::array()}, {"y", json::array()}, {"yaw", json::array()}};
  for (int i = 0; i < points; ++i) {
    t["t"].push_back(30.0 + 10.0 * i);
    t["x"].push_back(1.0 * i);
    t["y"].push_back(0.0);
    t["yaw"].push_back(i + 1 == points ? std::numbers::pi / 2 : 0.0);
  }
  return t;
}

TEST(TraverseTable, ARowEveryIntervalAndTheLastPoint) {
  // Points at 30, 40, ..., 130 s: rows at 30, 90 (the first 60 s after 30) and 130 (the last).
  const std::vector<TableRow> rows = traverseTable(trajectory(11), 0.0, 0.0, 60.0);
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_DOUBLE_EQ(rows[0].minutes, 0.0);
  EXPECT_DOUBLE_EQ(rows[1].minutes, 1.0);
  EXPECT_DOUBLE_EQ(rows[1].x, 6.0);
  EXPECT_DOUBLE_EQ(rows[1].distance, 6.0);
  EXPECT_DOUBLE_EQ(rows[2].minutes, 100.0 / 60.0);
  EXPECT_DOUBLE_EQ(rows[2].distance, 10.0);
  EXPECT_DOUBLE_EQ(rows[2].headingDeg, 90.0);
}

TEST(TraverseTable, DistanceCountsFromTheStartingPoint) {
  // The rover was 3 m behind the first point when the sequence went up.
  const std::vector<TableRow> rows = traverseTable(trajectory(2), -3.0, 0.0, 0.0);
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_DOUBLE_EQ(rows[0].distance, 3.0);
  EXPECT_DOUBLE_EQ(rows[1].distance, 4.0);
  EXPECT_TRUE(traverseTable(trajectory(0), 0.0, 0.0, 60.0).empty());
}

TEST(ScriptedRun, RecordsTheCommandCycleAndTheTable) {
  ScriptedRun run;
  run.link.uplink = 15.0;
  run.link.downlink = 20.0;
  run.uploadedAt = 30.0;
  run.reportAt = 152.5;
  run.distanceDriven = 6.5;
  run.finalState = "arrived";
  run.report = "sequence: 1\noutcome: arrived\n";
  run.log = {{12.5, "rover", "approaching -> arrived"}};
  run.table = traverseTable(trajectory(3), 0.0, 0.0, 10.0);
  EXPECT_TRUE(run.arrived());
  const json j = run.toJson();
  EXPECT_DOUBLE_EQ(j["command_cycle_s"].get<double>(), 122.5);
  EXPECT_DOUBLE_EQ(j["downlink_delay_s"].get<double>(), 20.0);
  EXPECT_EQ(j["final_state"], "arrived");
  EXPECT_EQ(j["log"][0]["text"], "approaching -> arrived");
  EXPECT_TRUE(ScriptedRun{}.toJson()["distance_driven_m"].is_null());
  ASSERT_EQ(j["table"].size(), 3U);
  EXPECT_EQ(j["table"][2].size(), j["table_columns"].size());
  EXPECT_DOUBLE_EQ(j["table"][2][4].get<double>(), 2.0);
  run.report = "sequence: 1\noutcome: aborted\n";
  EXPECT_FALSE(run.arrived());
}

TEST(ScriptedOperatorOptions, NamesWhatIsWrong) {
  ScriptedOperatorOptions o;
  EXPECT_NO_THROW(o.validate());
  o.pansDeg.clear();
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.pansDeg = {0.0, std::nan("")};
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.pansDeg = {0.0};
  o.rowEvery = -1.0;
  try {
    o.validate();
    FAIL() << "a negative row interval passed";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("row interval"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsr::console
