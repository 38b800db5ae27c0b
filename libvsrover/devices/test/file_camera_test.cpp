// SPDX-License-Identifier: GPL-2.0-or-later
// The image-file stereo camera: finding the pairs, the pinhole model from fields of view, and
// replay (order, rate, stamps, looping, refused files).
#include "vsrover/devices/file_camera.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::devices {
namespace {

namespace fs = std::filesystem;

// A fresh folder of this test process's own.
fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("vsr_file_camera_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A 32x24 grey image whose every pixel is \p value.
void writeImage(const fs::path& p, int value, int width = 32, int height = 24) {
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(height, width, CV_8UC1, cv::Scalar(value))));
}

robot::CameraModel model32x24() {
  return modelFromFov(32, 24, 28.0, 26.0, 0.25);
}

TEST(FilePairs, InAFolderSortedByName) {
  const fs::path d = freshDir("folder");
  writeImage(d / "b_left.png", 2);
  writeImage(d / "b_right.png", 3);
  writeImage(d / "a_left.png", 0);
  writeImage(d / "a_right.png", 1);
  writeImage(d / "unrelated.png", 9);
  const FilePairs pairs = pairsInFolder(d);
  ASSERT_EQ(pairs.size(), 2U);
  EXPECT_EQ(pairs[0].first, d / "a_left.png");
  EXPECT_EQ(pairs[0].second, d / "a_right.png");
  EXPECT_EQ(pairs[1].first, d / "b_left.png");
}

TEST(FilePairs, AFolderThatCannotBeReplayedIsAnIoErrorNamingWhy) {
  const fs::path d = freshDir("lonely");
  EXPECT_THROW(
      {
        try {
          (void)pairsInFolder(d / "missing");
        } catch (const IoError& e) {
          EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
          throw;
        }
      },
      IoError);
  EXPECT_THROW((void)pairsInFolder(d), IoError);  // no pair at all
  writeImage(d / "x_left.png", 0);
  try {
    (void)pairsInFolder(d);
    ADD_FAILURE() << "a left image without its right one was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("has no right image"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x_right.png"), std::string::npos) << e.what();
  }
}

TEST(FilePairs, FromTwoGlobsThatMustMatchAlike) {
  const fs::path d = freshDir("globs");
  for (int i = 0; i < 3; ++i) {
    writeImage(d / ("L" + std::to_string(i) + ".png"), i);
    writeImage(d / ("R" + std::to_string(i) + ".png"), i);
  }
  const FilePairs pairs = pairsFromGlobs((d / "L*.png").string(), (d / "R*.png").string());
  ASSERT_EQ(pairs.size(), 3U);
  EXPECT_EQ(pairs[2].first, d / "L2.png");
  EXPECT_EQ(pairs[2].second, d / "R2.png");
  writeImage(d / "R3.png", 3);
  try {
    (void)pairsFromGlobs((d / "L*.png").string(), (d / "R*.png").string());
    ADD_FAILURE() << "3 left and 4 right images were paired";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("matches 3 files"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)pairsFromGlobs((d / "none*.png").string(), (d / "R*.png").string()), IoError);
}

TEST(FileCameraModel, FromFieldsOfViewWithTheCentreInTheMiddle) {
  const robot::CameraModel m = modelFromFov(640, 480, 28.0, 26.0, 0.25);
  EXPECT_NEAR(m.px, 320.0 / std::tan(14.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_NEAR(m.py, 240.0 / std::tan(13.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(m.u0, 319.5);
  EXPECT_DOUBLE_EQ(m.v0, 239.5);
  EXPECT_DOUBLE_EQ(m.baseline, 0.25);
  EXPECT_THROW((void)modelFromFov(640, 480, 180.0, 26.0, 0.25), InvalidArgument);
  EXPECT_THROW((void)modelFromFov(640, 480, 28.0, 0.5, 0.25), InvalidArgument);
  EXPECT_THROW((void)modelFromFov(640, 480, 28.0, 26.0, 0.0), InvalidArgument);
}

TEST(FileStereoCamera, ReplaysThePairsInOrderAtTheRateStampedWithTheRealtimeClock) {
  const fs::path d = freshDir("replay");
  for (int i = 0; i < 3; ++i) {
    writeImage(d / ("f" + std::to_string(i) + "_left.png"), 10 * i);
    writeImage(d / ("f" + std::to_string(i) + "_right.png"), 10 * i + 5);
  }
  FileStereoCamera cam(pairsInFolder(d), model32x24(), 20.0, false);
  EXPECT_EQ(cam.model().width, 32);
  const auto start = std::chrono::steady_clock::now();
  robot::StereoFrame f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(cam.grab(f, 1.0)) << i;
    EXPECT_EQ(f.left(0, 0), 10 * i);
    EXPECT_EQ(f.right(31, 23), 10 * i + 5);
    EXPECT_EQ(f.sequence, static_cast<std::uint64_t>(i + 1));
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    EXPECT_NEAR(f.time, now, 0.5);
  }
  // Three pairs at 20 Hz: the third is due 0.1 s after the first.
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.09);
  EXPECT_TRUE(cam.finished());
  EXPECT_FALSE(cam.grab(f, 0.01));
}

TEST(FileStereoCamera, LoopsWhenAskedAndTimesOutBeforeThePairIsDue) {
  const fs::path d = freshDir("loop");
  writeImage(d / "a_left.png", 1);
  writeImage(d / "a_right.png", 2);
  FileStereoCamera cam(pairsInFolder(d), model32x24(), 2.0, true);
  robot::StereoFrame f;
  ASSERT_TRUE(cam.grab(f, 1.0));
  EXPECT_FALSE(cam.grab(f, 0.05));  // the next one is due 0.5 s later
  ASSERT_TRUE(cam.grab(f, 1.0));    // the same pair again
  EXPECT_EQ(f.left(0, 0), 1);
  EXPECT_EQ(f.sequence, 2U);
  EXPECT_FALSE(cam.finished());
}

TEST(FileStereoCamera, RefusesABadRateAWrongSizeAndAnUnreadableFile) {
  const fs::path d = freshDir("refused");
  writeImage(d / "a_left.png", 1, 40, 30);
  writeImage(d / "a_right.png", 2, 40, 30);
  EXPECT_THROW(FileStereoCamera(pairsInFolder(d), model32x24(), 0.0, false), InvalidArgument);
  EXPECT_THROW(FileStereoCamera({}, model32x24(), 10.0, false), InvalidArgument);
  FileStereoCamera wrongSize(pairsInFolder(d), model32x24(), 10.0, false);
  robot::StereoFrame f;
  try {
    (void)wrongSize.grab(f, 1.0);
    ADD_FAILURE() << "a 40x30 image was accepted for a 32x24 camera";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("is 40x30, the camera model 32x24"), std::string::npos)
        << e.what();
  }
  { std::ofstream(d / "b_left.png") << "not an image"; }
  FileStereoCamera unreadable({{d / "b_left.png", d / "a_right.png"}}, model32x24(), 10.0, false);
  EXPECT_THROW((void)unreadable.grab(f, 1.0), IoError);
}

TEST(FileStereoCamera, RefusesATruncatedImageNamingIt) {
  const fs::path d = freshDir("truncated");
  // A textured 32x24 PNG, then its first half as the left image of a second pair.
  cv::Mat noise(24, 32, CV_8UC1);
  cv::randu(noise, 0, 256);
  ASSERT_TRUE(cv::imwrite((d / "whole.png").string(), noise));
  std::string bytes;
  {
    std::ifstream in(d / "whole.png", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(bytes.size(), 100U);
  { std::ofstream(d / "a_left.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2); }
  writeImage(d / "a_right.png", 2);
  FileStereoCamera cam(pairsInFolder(d), model32x24(), 10.0, false);
  robot::StereoFrame f;
  try {
    (void)cam.grab(f, 1.0);
    ADD_FAILURE() << "the first half of a PNG was accepted";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("image '" + (d / "a_left.png").string() + "' is truncated"),
              std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace vsr::devices
