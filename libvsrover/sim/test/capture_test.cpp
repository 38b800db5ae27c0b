// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated calibration capture: files, manifest, and geometry (disparity = f B / Z).
#include "vsrover/sim/capture.h"

#include <cmath>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include <gtest/gtest.h>

#include "vsrover/core/data_path.h"
#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/sim/texture.h"

namespace vsr::sim {
namespace {

TEST(Capture, WritesPairsAndAManifestWithTrueDistancesAndPixels) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vsr_capture_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  CaptureOptions c;
  c.targets = 4;
  c.distantTargets = 1;
  c.maxOffsetPixels = 40.0;
  SimulatorOptions o;
  o.cameras.noiseSigma = 1.0;
  const std::vector<CaptureTarget> out = writeCaptureSet(dir, c, o, DataPath::standard());
  ASSERT_EQ(out.size(), 5U);
  const YAML::Node m = YAML::LoadFile((dir / "manifest.yaml").string());
  EXPECT_EQ(m["format"].as<std::string>(), "vsrover-capture-1");
  EXPECT_EQ(m["image_size"][0].as<int>(), 640);
  EXPECT_EQ(m["image_size"][1].as<int>(), 480);
  EXPECT_DOUBLE_EQ(m["camera"]["baseline_m"].as<double>(), 0.25);
  ASSERT_EQ(m["targets"].size(), 5U);
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 28.0, 26.0);
  const double expected[4] = {2.0, 2.0 * std::cbrt(6.0), 2.0 * std::cbrt(36.0), 12.0};
  for (std::size_t i = 0; i < 5; ++i) {
    const YAML::Node t = m["targets"][i];
    EXPECT_EQ(t["name"].as<std::string>(), out[i].name);
    const double d = t["distance_m"].as<double>();
    if (i < 4) {
      EXPECT_NEAR(d, expected[i],
                  0.02);  // boards placed for the centred head; offsets move the camera
    } else {
      EXPECT_EQ(out[i].name, "far1");
      EXPECT_GE(d, 50.0);
    }
    const double u = t["pixel"][0].as<double>();
    const double v = t["pixel"][1].as<double>();
    EXPECT_LE(std::abs(u - cam.u0), 41.0);
    EXPECT_LE(std::abs(v - cam.v0), 41.0);
    // Parallel cameras: disparity f B / Z, Z the depth (within the small off-centre angle).
    EXPECT_NEAR(out[i].disparity, cam.px * 0.25 / d, 0.01 * cam.px * 0.25 / d + 0.05);
    const GrayImage left = imageio::readGrayImage(dir / t["left"].as<std::string>());
    const GrayImage right = imageio::readGrayImage(dir / t["right"].as<std::string>());
    ASSERT_EQ(left.width(), 640);
    ASSERT_EQ(right.height(), 480);
    // The target point shows the textured board, not sky (whose only texture is sensor noise,
    // sigma 1): grey-level spread in a 41x41 window.
    double s = 0.0;
    double s2 = 0.0;
    for (int y = -20; y <= 20; ++y) {
      for (int x = -20; x <= 20; ++x) {
        const double p = left(static_cast<int>(u) + x, static_cast<int>(v) + y);
        s += p;
        s2 += p * p;
      }
    }
    const double n = 41.0 * 41.0;
    EXPECT_GT(std::sqrt(s2 / n - (s / n) * (s / n)), 4.0) << out[i].name;
  }
  std::filesystem::remove_all(dir);
  c.targets = 1;
  EXPECT_THROW((void)writeCaptureSet(dir, c, o, DataPath::standard()), InvalidArgument);
}

}  // namespace
}  // namespace vsr::sim
