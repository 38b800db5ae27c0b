// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim as a user runs it (started with posix_spawn, waited for by process id): render and
// capture-calibration write what they say; bad input gives exit 1 with a message naming it, a
// bad command line exit 2.
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <gtest/gtest.h>

#include "vsrover_test/process.h"

namespace {
namespace fs = std::filesystem;

using vsr::test::ProcessResult;

ProcessResult run(const std::vector<std::string>& args) {
  return vsr::test::runProgram(VSR_SIM, args);
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> pngSize(const fs::path& p) {
  const std::string s = vsr::test::readFile(p);
  if (s.size() < 24 || s.substr(1, 3) != "PNG") return {0, 0};
  const auto be = [&](std::size_t i) {
    return (static_cast<unsigned char>(s[i]) << 24) | (static_cast<unsigned char>(s[i + 1]) << 16) |
           (static_cast<unsigned char>(s[i + 2]) << 8) | static_cast<unsigned char>(s[i + 3]);
  };
  return {be(16), be(20)};
}

class SimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("vsr_sim_cli_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = dir_ / "tiny.yaml";
    std::ofstream(scenario_) << "name: tiny\n"
                                "description: \"a box 5 m ahead\"\n"
                                "terrain: {origin: [-4, -6], size: [14, 12], spacing: 0.5}\n"
                                "features:\n"
                                "  - name: box\n"
                                "    shape: box\n"
                                "    position: [5.5, 0.3]\n"
                                "    size: [1, 1.6, 0.8]\n"
                                "    texture: {procedural: cells, size: 128, scale: 16}\n"
                                "target: {feature: box, point: [0, 0.4]}\n"
                                "route: {speed: 0.09, stop_distance: 3.5}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  fs::path scenario_;
};

TEST_F(SimCli, RenderWritesFramesMapPlotSheetAndTruth) {
  const fs::path out = dir_ / "out";
  const ProcessResult r = run({"render", scenario_.string(), "-o", out.string(), "--frames", "2",
                               "--map", "--plot", "--sheet", "100"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("tiny: arrived"), std::string::npos) << r.out;
  for (const char* f :
       {"frame000_left.png", "frame000_right.png", "frame001_left.png", "frame001_right.png"}) {
    EXPECT_EQ(pngSize(out / f), (std::pair<int, int>{640, 480})) << f;
  }
  EXPECT_GT(pngSize(out / "map.png").first, 100);
  EXPECT_GT(pngSize(out / "attitude.png").first, 100);
  EXPECT_EQ(pngSize(out / "sheet.png").second, 100);
  const nlohmann::json j = nlohmann::json::parse(vsr::test::readFile(out / "truth.json"));
  EXPECT_TRUE(j["arrived"].get<bool>());
  ASSERT_EQ(j["frames"].size(), 2U);
  EXPECT_EQ(j["frames"][1]["left_image"], "frame001_left.png");
  EXPECT_TRUE(j["frames"][0]["left"]["visible"].get<bool>());
  EXPECT_LE(j["final_ground_distance_m"].get<double>(), 3.5);
  EXPECT_GT(j["distance_driven_m"].get<double>(), 1.0);
  // One CSV row per control cycle (10 Hz) plus the header.
  const std::string csv = vsr::test::readFile(out / "truth.csv");
  const auto lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_NEAR(static_cast<double>(lines - 1), j["simulated_s"].get<double>() * 10.0 + 1.0, 1.5);
  EXPECT_EQ(csv.rfind("t_s,x_m,y_m,z_m,yaw_deg", 0), 0U);
}

TEST_F(SimCli, CaptureCalibrationWritesAManifestInTheCalibrationFormat) {
  const fs::path out = dir_ / "capture";
  const ProcessResult r = run({"capture-calibration", "--scenario", scenario_.string(), "-o",
                               out.string(), "--targets", "3", "--distant", "1", "--seed", "5"});
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node m = YAML::LoadFile((out / "manifest.yaml").string());
  EXPECT_EQ(m["format"].as<std::string>(), "vsrover-capture-1");
  ASSERT_EQ(m["targets"].size(), 4U);
  EXPECT_EQ(m["targets"][3]["name"].as<std::string>(), "far1");
  EXPECT_GE(m["targets"][3]["distance_m"].as<double>(), 50.0);
  EXPECT_EQ(pngSize(out / m["targets"][0]["left"].as<std::string>()),
            (std::pair<int, int>{640, 480}));
}

TEST_F(SimCli, BadInputIsRefusedWithAMessage) {
  std::ofstream(dir_ / "bad.yaml")
      << "name: bad\ntarget: {feature: nothing}\nterrain: {spasing: 1}\n";
  ProcessResult r = run({"render", (dir_ / "bad.yaml").string(), "-o", (dir_ / "o").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.yaml:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("terrain.spasing"), std::string::npos) << r.err;
  r = run({"capture-calibration", "-o", (dir_ / "c").string(), "--targets", "1"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("capture targets 1"), std::string::npos) << r.err;
  r = run({"render", scenario_.string(), "-o", (dir_ / "o").string(), "--frames", "-1"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames -1"), std::string::npos) << r.err;
  EXPECT_EQ(run({}).status, 2);                       // no subcommand
  EXPECT_EQ(run({"render"}).status, 2);               // missing arguments
  EXPECT_EQ(run({"fly", "--to", "mars"}).status, 2);  // unknown subcommand
}

}  // namespace
