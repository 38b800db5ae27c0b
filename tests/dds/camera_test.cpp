// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-camera across processes, replaying real 640x480 imagery from files: frames arrive
// pixel-exact; the fault drills drop every Nth frame and delay frames, and the client sees it
// (gaps in time, age).
#include "vsrover/transport/camera.h"

#include <cstring>
#include <map>
#include <numbers>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "harness.h"

#include "vsrover_test/data.h"

namespace vsr::ddstest {
namespace {

// Four stereo pairs cut from a real texture, written as NAME_left.png / NAME_right.png.
fs::path writeSequence() {
  const fs::path dir = logDir() / "frames";
  fs::create_directories(dir);
  const cv::Mat tex = vsr::test::loadGrayMat(vsr::test::dataFile("gravel.png"));
  cv::Mat big;
  cv::resize(tex, big, cv::Size(720, 540), 0, 0, cv::INTER_LINEAR);
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "f%03d", i);
    cv::imwrite((dir / (std::string(name) + "_left.png")).string(),
                big(cv::Rect(10 * i, 20, 640, 480)));
    cv::imwrite((dir / (std::string(name) + "_right.png")).string(),
                big(cv::Rect(10 * i + 16, 20, 640, 480)));
  }
  return dir;
}

bool sameAsFile(const GrayImage& img, const fs::path& file) {
  const cv::Mat m = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (m.cols != img.width() || m.rows != img.height()) return false;
  for (int y = 0; y < m.rows; ++y) {
    if (std::memcmp(m.ptr(y), img.row(y), static_cast<std::size_t>(m.cols)) != 0) return false;
  }
  return true;
}

TEST(CameraProcess, ReplaysFilesPixelExact) {
  const fs::path dir = writeSequence();
  transport::Participant p(domainOptions());
  transport::DdsStereoCamera cam(p, transport::DdsStereoCameraOptions{ns()});
  Process camera("vsr-camera", VSR_CAMERA_EXE,
                 {"--backend", "files", "--dir", dir.string(), "--rate", "20", "--loop"});
  ASSERT_TRUE(cam.waitForServer(10.0));
  const robot::CameraModel m = cam.model();
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_NEAR(m.px, 320.0 / std::tan(14.0 * std::numbers::pi / 180.0), 1e-6);
  int matched = 0;
  for (int k = 0; k < 8; ++k) {
    robot::StereoFrame f;
    ASSERT_TRUE(cam.grab(f, 3.0));
    for (int i = 0; i < 4; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "f%03d", i);
      if (sameAsFile(f.left, dir / (std::string(name) + "_left.png"))) {
        EXPECT_TRUE(sameAsFile(f.right, dir / (std::string(name) + "_right.png"))) << name;
        ++matched;
      }
    }
  }
  EXPECT_EQ(matched, 8);
}

TEST(CameraProcess, DropAndDelayDrillsShowAtTheClient) {
  const fs::path dir = writeSequence();
  transport::Participant p(domainOptions());
  transport::DdsStereoCamera cam(p, transport::DdsStereoCameraOptions{ns()});
  Process camera("vsr-camera", VSR_CAMERA_EXE,
                 {"--backend", "files", "--dir", dir.string(), "--rate", "20", "--loop",
                  "--drop-every", "3", "--delay", "0.1"});
  ASSERT_TRUE(cam.waitForServer(10.0));
  std::vector<double> times;
  double minAge = 1e9;
  while (times.size() < 16) {
    robot::StereoFrame f;
    ASSERT_TRUE(cam.grab(f, 3.0));
    times.push_back(f.time);
    minAge = std::min(minAge, cam.lastTiming().age);
  }
  // Frames are captured every 50 ms and every third is dropped: of the published ones, every
  // other interval is 100 ms (1, 2, -, 4, 5, -, 7 ...). A capture that wakes late on a loaded
  // machine shortens the interval after it, so single intervals are not checked against the
  // period; the stamps only have to increase (no frame twice), and the span of 15 intervals
  // holds about 22 capture periods (1.1 s; 0.75 s if nothing were dropped).
  int gaps = 0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double dt = times[i] - times[i - 1];
    EXPECT_GT(dt, 0.0);
    if (dt > 0.075) ++gaps;
  }
  EXPECT_GT(times.back() - times.front(), 0.95);
  EXPECT_GE(gaps, 4);
  EXPECT_LE(gaps, 10);
  EXPECT_GE(minAge, 0.1);  // every frame was held back
  EXPECT_LT(minAge, 0.5);
}

}  // namespace
}  // namespace vsr::ddstest
