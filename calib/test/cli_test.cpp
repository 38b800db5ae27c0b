// SPDX-License-Identifier: GPL-2.0-or-later
// The programs as a user runs them: vsr-calibrate and vsr-range on the shipped capture set (the
// simulator's, data/calib/twelve-targets) and the interim generator vsr-make-captures, started
// with posix_spawn and waited for by process id; exit codes, files written, messages.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "vsrover/stereo/calibration.h"
#include "vsrover/stereo/capture_set.h"
#include "vsrover_test/process.h"

namespace vsr {
namespace {
namespace fs = std::filesystem;

fs::path shipped() {
  return fs::path(VSR_SOURCE_DIR) / "data/calib/twelve-targets";
}

using test::ProcessResult;

ProcessResult run(const std::string& program, const std::vector<std::string>& args) {
  return test::runProgram(program, args);
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        (std::string("vsr_cli_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Cli, CalibrateWritesCalibrationReportAndPlot) {
  const fs::path cal = dir_ / "calib.yaml";
  const fs::path png = dir_ / "fig.png";
  const fs::path txt = dir_ / "report.txt";
  const ProcessResult r =
      run(VSR_CALIBRATE, {shipped().string(), "-o", cal.string(), "--plot", png.string(),
                          "--report", txt.string(), "--csv", (dir_ / "t.csv").string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("leave-one-out"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("t12"), std::string::npos);
  EXPECT_NE(r.out.find("far1"), std::string::npos);  // the simulator's distant target
  EXPECT_EQ(test::readFile(txt).substr(0, 9), "Settings:");
  const std::string csv = test::readFile(dir_ / "t.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "name,distance_m,disparity_px,vertical_px,score,margin,inverse_range_m,inverse_error_m,"
            "inverse_loo_error_m,poly4_range_m,poly4_error_m,poly4_loo_error_m");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 14);  // header, 12 boards, far1
  const StereoCalibration c = StereoCalibration::load(cal);
  EXPECT_TRUE(c.inverse && c.poly4);
  EXPECT_NE(c.createdBy.find("vsr-calibrate"), std::string::npos);
  const std::string head = test::readFile(png).substr(0, 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(fs::file_size(png), 20000U);
}

TEST_F(Cli, CalibrateErrorsAndUsage) {
  ProcessResult r =
      run(VSR_CALIBRATE, {(dir_ / "none").string(), "-o", (dir_ / "c.yaml").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  r = run(VSR_CALIBRATE, {shipped().string()});  // no -o
  EXPECT_EQ(r.status, 2);
  r = run(VSR_CALIBRATE,
          {shipped().string(), "-o", (dir_ / "c.yaml").string(), "--model", "cubic"});
  EXPECT_EQ(r.status, 2);
  r = run(VSR_CALIBRATE,
          {shipped().string(), "-o", (dir_ / "c.yaml").string(), "--template", "32by32"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("32by32"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "c.yaml"));
}

TEST_F(Cli, CalibrateReadsOptionsFromYamlAndFlagsOverrideThem) {
  // Board t02 (moon texture) has 44 % strong DoG 4/8 pixels: the texture test is relaxed.
  std::ofstream(dir_ / "opts.yaml") << "correlator:\n  front_end: {subsample: none, dog: [4, 8]}\n"
                                       "  template: [48, 48]\n"
                                       "  texture: {min_strong_fraction: 0.4}\n"
                                       "models: [inverse]\n";
  const fs::path cal = dir_ / "c.yaml";
  ProcessResult r =
      run(VSR_CALIBRATE, {shipped().string(), "-o", cal.string(), "--config",
                          (dir_ / "opts.yaml").string(), "--template", "40x40", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const StereoCalibration c = StereoCalibration::load(cal);
  EXPECT_EQ(c.settings.subsample, std::nullopt);
  EXPECT_EQ(c.settings.dog, (DogOptions{4, 8}));
  EXPECT_EQ(c.settings.templateSize, (Size{40, 40}));
  EXPECT_TRUE(c.inverse.has_value());
  EXPECT_FALSE(c.poly4.has_value());
  std::ofstream(dir_ / "bad.yaml") << "correlator:\n  max_disparty: 100\n";
  r = run(VSR_CALIBRATE,
          {shipped().string(), "-o", cal.string(), "--config", (dir_ / "bad.yaml").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.yaml:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("max_disparty"), std::string::npos) << r.err;
}

// The shipped calibrations are what vsr-calibrate makes of the shipped set with the documented
// commands (docs/calibration.md), not stale files.
TEST_F(Cli, ShippedCalibrationsAreTheCalibrationsOfTheShippedSet) {
  const fs::path data = fs::path(VSR_SOURCE_DIR) / "data/calib";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"twelve-targets-128x120.yaml", {}},
      {"twelve-targets-full.yaml", {"--config", (data / "full-resolution-options.yaml").string()}}};
  for (const auto& [file, extra] : cases) {
    const fs::path cal = dir_ / file;
    std::vector<std::string> args{shipped().string(), "-o", cal.string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = run(VSR_CALIBRATE, args);
    ASSERT_EQ(r.status, 0) << file << ": " << r.err;
    const StereoCalibration made = StereoCalibration::load(cal);
    const StereoCalibration kept = StereoCalibration::load(data / file);
    EXPECT_EQ(made.settings.subsample, kept.settings.subsample) << file;
    EXPECT_EQ(made.settings.templateSize, kept.settings.templateSize) << file;
    EXPECT_NEAR(made.rollDeg, kept.rollDeg, 1e-6) << file;
    for (const RangeModelKind k : {RangeModelKind::kInverse, RangeModelKind::kPoly4}) {
      const std::vector<double> a = made.model(k).params();
      const std::vector<double> b = kept.model(k).params();
      ASSERT_EQ(a.size(), b.size()) << file;
      for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i], b[i], 1e-6 * (1.0 + std::abs(b[i]))) << file << " parameter " << i;
    }
  }
}

TEST_F(Cli, RangeWithCalibrationAsJson) {
  const fs::path cal = dir_ / "calib.yaml";
  ASSERT_EQ(run(VSR_CALIBRATE, {shipped().string(), "-o", cal.string(), "-q"}).status, 0);
  const CaptureSet set = loadCaptureSet(shipped());
  const CaptureTarget& t = set.targets[5];  // t06, 4.5 m
  const ProcessResult r =
      run(VSR_RANGE, {t.left.string(), t.right.string(), std::to_string(t.pixel->x),
                      std::to_string(t.pixel->y), "--calib", cal.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_NEAR(j["range_m"].get<double>(), t.distance, 0.02 * t.distance);
  EXPECT_GT(j["sigma_m"].get<double>(), 0.0);
  EXPECT_GT(j["disparity_px"].get<double>(), 50.0);
  EXPECT_EQ(j["model"], "inverse");

  // Other settings than the calibration's are refused; a blank point is "not valid" (3).
  ProcessResult bad = run(VSR_RANGE, {t.left.string(), t.right.string(), "320", "240", "--calib",
                                      cal.string(), "--subsample", "none"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("other settings"), std::string::npos) << bad.err;
  bad = run(VSR_RANGE, {t.left.string(), t.right.string(), "60", "420", "--json"});
  EXPECT_EQ(bad.status, 3) << bad.err;
  EXPECT_FALSE(nlohmann::json::parse(bad.out)["valid"].get<bool>());
  bad = run(VSR_RANGE, {(dir_ / "missing.png").string(), t.right.string(), "320", "240"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("missing.png"), std::string::npos);
  bad = run(VSR_RANGE, {t.left.string(), t.right.string(), "320"});
  EXPECT_EQ(bad.status, 2);
  bad = run(VSR_RANGE, {t.left.string(), t.right.string(), "320", "240", "--dog", "14,10"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("14"), std::string::npos) << bad.err;
}

TEST_F(Cli, RangeTextOutputWithoutCalibration) {
  const CaptureSet set = loadCaptureSet(shipped());
  const CaptureTarget& t = set.targets[0];
  const ProcessResult r =
      run(VSR_RANGE, {t.left.string(), t.right.string(), std::to_string(t.pixel->x),
                      std::to_string(t.pixel->y), "--subsample", "none", "--template", "48x48",
                      "--dog", "4,8"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("disparity 16"), std::string::npos) << r.out;  // ~160 px at 2 m
  EXPECT_NE(r.out.find("subsample none, DoG 4/8, template 48x48"), std::string::npos) << r.out;
}

TEST_F(Cli, MakeCapturesWritesALoadableSet) {
  const ProcessResult r =
      run(VSR_MAKE_CAPTURES, {(dir_ / "set").string(), "--seed", "7", "--distances", "2,4,8,inf"});
  ASSERT_EQ(r.status, 0) << r.err;
  const CaptureSet s = loadCaptureSet(dir_ / "set");
  ASSERT_EQ(s.targets.size(), 4U);
  EXPECT_TRUE(std::isinf(s.targets[3].distance));
  EXPECT_TRUE(fs::exists(s.targets[0].left));
  EXPECT_EQ(run(VSR_MAKE_CAPTURES, {(dir_ / "x").string(), "--distances", "2,-1"}).status, 1);
}

}  // namespace
}  // namespace vsr
