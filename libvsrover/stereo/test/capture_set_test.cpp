// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/capture_set.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr {
namespace {
namespace fs = std::filesystem;

class CaptureSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("vsr_capture_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const cv::Mat img(48, 64, CV_8UC1, cv::Scalar(100));
    cv::imwrite((dir_ / "a_left.png").string(), img);
    cv::imwrite((dir_ / "a_right.png").string(), img);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  // The error message loadCaptureSet() gives, or "" when it loads.
  std::string error(const fs::path& p) const {
    try {
      (void)loadCaptureSet(p);
    } catch (const Exception& e) {
      return e.what();
    }
    return "";
  }
  static std::string yaml(const std::string& targets) {
    return "format: vsrover-capture-1\ndescription: test\nimage_size: [64, 48]\n"
           "camera: {baseline_m: 0.25, hfov_deg: 28.0, vfov_deg: 26.0}\ntargets:\n" +
           targets;
  }

  fs::path dir_;
};

TEST_F(CaptureSetTest, ReadsYamlWithPixelRegionAndDistantTargets) {
  write("manifest.yaml", yaml("  - {name: t01, left: a_left.png, right: a_right.png, pixel: [32.5, "
                              "20], distance_m: 2.0}\n"
                              "  - {name: t02, left: a_left.png, right: a_right.png, region: [10, "
                              "10, 20, 20], distance_m: 3}\n"
                              "  - {name: far, left: a_left.png, right: a_right.png, pixel: [30, "
                              "24], distance_m: .inf}\n"));
  const CaptureSet s = loadCaptureSet(dir_);
  EXPECT_EQ(s.imageSize, (Size{64, 48}));
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_DOUBLE_EQ(s.camera->baselineM, 0.25);
  ASSERT_EQ(s.targets.size(), 3U);
  EXPECT_EQ(s.targets[0].left, dir_ / "a_left.png");
  ASSERT_TRUE(s.targets[0].pixel.has_value());
  EXPECT_DOUBLE_EQ(s.targets[0].pixel->x, 32.5);
  ASSERT_TRUE(s.targets[1].region.has_value());
  EXPECT_EQ(*s.targets[1].region, (Rect{10, 10, 20, 20}));
  EXPECT_TRUE(std::isinf(s.targets[2].distance));
}

TEST_F(CaptureSetTest, WritesAManifestThatReadsBack) {
  CaptureSet s;
  s.manifest = dir_ / "manifest.yaml";
  s.description = "round trip";
  s.imageSize = Size{64, 48};
  s.targets.push_back(CaptureTarget{"t01", dir_ / "a_left.png", dir_ / "a_right.png",
                                    Point2d{1.5, 2.0}, std::nullopt, 4.25});
  s.targets.push_back(CaptureTarget{"far", dir_ / "a_left.png", dir_ / "a_right.png", Point2d{3, 4},
                                    std::nullopt, INFINITY});
  saveCaptureManifest(s);
  const CaptureSet r = loadCaptureSet(s.manifest);
  EXPECT_EQ(r.description, "round trip");
  ASSERT_EQ(r.targets.size(), 2U);
  EXPECT_EQ(r.targets[0].left, dir_ / "a_left.png");
  EXPECT_DOUBLE_EQ(r.targets[0].distance, 4.25);
  EXPECT_TRUE(std::isinf(r.targets[1].distance));
  EXPECT_DOUBLE_EQ(r.targets[1].pixel->y, 4.0);
}

TEST_F(CaptureSetTest, ReadsCsv) {
  write("manifest.csv",
        "name,left,right,x,y,distance_m\n"
        "t01,a_left.png,a_right.png,32,20,2.5\n"
        "# a comment\n"
        "far,a_left.png,a_right.png,30,24,inf\n");
  const CaptureSet s = loadCaptureSet(dir_);
  EXPECT_EQ(s.imageSize, (Size{64, 48}));  // from the first image
  ASSERT_EQ(s.targets.size(), 2U);
  EXPECT_DOUBLE_EQ(s.targets[0].distance, 2.5);
  EXPECT_TRUE(std::isinf(s.targets[1].distance));
}

TEST_F(CaptureSetTest, ErrorsNameTheProblem) {
  const std::string good = "left: a_left.png, right: a_right.png";
  const auto check = [&](const std::string& targets, const std::string& expected) {
    write("manifest.yaml", yaml(targets));
    const std::string e = error(dir_);
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in: " << e;
  };
  check("  - {name: t01, " + good + ", pixel: [32, 20]}\n",
        "missing field 'targets[0].distance_m'");
  check("  - {name: t01, left: a_left.png, pixel: [32, 20], distance_m: 2}\n", "right");
  check("  - {name: t01, " + good + ", distance_m: 2}\n", "exactly one of 'pixel'");
  check("  - {name: t01, " + good + ", pixel: [100, 20], distance_m: 2}\n",
        "outside the 64x48 image");
  check("  - {name: t01, " + good + ", pixel: [32, 20], distance_m: .nan}\n", "finite");
  check("  - {name: t01, " + good + ", pixel: [32, 20], distance_m: -1}\n", "positive distance");
  check("  - {name: t01, " + good + ", pixel: [32, 20], distance_m: two}\n", "must be a number");
  check("  - {name: t01, " + good + ", pixel: [32, 20], distance: 2}\n", "unknown field");
  check("  - {name: t01, " + good +
            ", pixel: [32, 20], distance_m: 2}\n"
            "  - {name: t01, " +
            good + ", pixel: [30, 20], distance_m: 3}\n",
        "repeats the target name");
  check("  - {name: t01, " + good + ", region: [60, 40, 10, 10], distance_m: 2}\n", "region");
  write("manifest.yaml", "format: vsrover-capture-1\ntargets: [\n");
  EXPECT_NE(error(dir_).find("not valid YAML"), std::string::npos) << error(dir_);
  write("manifest.yaml", "format: something-else\nimage_size: [64, 48]\ntargets: []\n");
  EXPECT_NE(error(dir_).find("vsrover-capture-1"), std::string::npos);
  EXPECT_NE(error(dir_ / "nowhere").find("does not exist"), std::string::npos);
  fs::remove(dir_ / "manifest.yaml");
  EXPECT_NE(error(dir_).find("no manifest.yaml"), std::string::npos);
  write("manifest.csv", "name,left,right,x,y\nt01,a_left.png,a_right.png,1,2\n");
  EXPECT_NE(error(dir_).find("header"), std::string::npos);
  write("manifest.csv", "name,left,right,x,y,distance_m\nt01,a_left.png,a_right.png,1,nan,2\n");
  EXPECT_NE(error(dir_).find("'y' must be a finite number"), std::string::npos) << error(dir_);
  write("manifest.csv", "name,left,right,x,y,distance_m\nt01,missing.png,a_right.png,1,2,2\n");
  EXPECT_NE(error(dir_).find("missing.png"), std::string::npos) << error(dir_);
}

}  // namespace
}  // namespace vsr
