// SPDX-License-Identifier: GPL-2.0-or-later
// The simulator as a whole: determinism, truth visibility, lighting, misalignment, textures.
#include "vsrover/sim/simulator.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"
#include "vsrover/sim/texture.h"
#include "vsrover/sim/world.h"

namespace vsr::sim {
namespace {

WorldSpec scene() {
  WorldSpec w = testing::flatWorld(60.0);
  TerrainComponent roll;
  roll.amplitude = 0.1;
  roll.wavelength = 5.0;
  w.terrain.components.push_back(roll);
  w.terrain.randomRocks.density = 0.1;
  FeatureSpec f = testing::board("target", 9.0, 0.3, 0.6, 1.2, 0.8, 128.0);
  f.texture.procedural = "cells";
  f.texture.size = 128;
  f.texture.scale = 16;
  f.texture.contrast = 1.0;
  f.texture.mean = -1.0;
  f.texelSize = 0.004;
  w.features.push_back(f);
  FeatureSpec wall = testing::board("wall", 5.0, 0.3, 1.25, 1.6, 2.5, 60.0);
  wall.y = -3.0;  // out of the line of sight at first
  w.features.push_back(wall);
  return w;
}

SimulatorOptions options() {
  SimulatorOptions o;
  o.cameras.noiseSigma = 2.0;
  return o;
}

// Drives a few seconds, rendering every 0.5 s; returns the frames.
std::vector<StereoFrame> run(Simulator& sim) {
  std::vector<StereoFrame> frames;
  for (int k = 0; k < 6; ++k) {
    frames.push_back(sim.renderStereo());
    sim.setDriveCommand(0.08, 0.05);
    sim.setHeadAngles(sim.headAnglesFor(sim.target()).first,
                      sim.headAnglesFor(sim.target()).second);
    sim.step(0.5);
  }
  return frames;
}

TEST(Simulator, SameSeedSameImagesOtherSeedOtherNoise) {
  const TargetSpec target{"target", 0.0, 0.4};
  Simulator a(scene(), options(), target, DataPath(), 42);
  Simulator b(scene(), options(), target, DataPath(), 42);
  Simulator c(scene(), options(), target, DataPath(), 43);
  const std::vector<StereoFrame> fa = run(a);
  const std::vector<StereoFrame> fb = run(b);
  const std::vector<StereoFrame> fc = run(c);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) {
    EXPECT_EQ(fa[k].index, k);
    EXPECT_TRUE(std::equal(fa[k].left.data(), fa[k].left.data() + fa[k].left.size().area(),
                           fb[k].left.data()));
    EXPECT_TRUE(std::equal(fa[k].right.data(), fa[k].right.data() + fa[k].right.size().area(),
                           fb[k].right.data()));
    EXPECT_EQ(fa[k].truth.chassis.x, fb[k].truth.chassis.x);
    EXPECT_EQ(fa[k].truth.left.pixel, fb[k].truth.left.pixel);
    // Another seed: other rocks and other noise, so other pixels.
    long differ = 0;
    for (long i = 0; i < fa[k].left.size().area(); ++i)
      differ += fa[k].left.data()[i] != fc[k].left.data()[i] ? 1 : 0;
    EXPECT_GT(differ, fa[k].left.size().area() / 4);
  }
  // The rover moved and the noise is fresh from frame to frame.
  EXPECT_GT(fa.back().truth.odometer, 0.15);
  EXPECT_GT(fa.back().truth.chassis.yaw, 0.05);
  // Yaw rate: the commanded turn rate once the command is through the latency and the ramp.
  EXPECT_NEAR(fa.back().truth.yawRate, 0.05, 1e-3);
  EXPECT_NEAR(fa.back().truth.yawRate, fa.back().truth.drive.w, 1e-3);
}

TEST(Simulator, SensorNoiseHasTheConfiguredSigma) {
  SimulatorOptions o = options();
  o.cameras.noiseSigma = 3.0;
  Simulator sim(scene(), o, TargetSpec{"target", 0.0, 0.4}, DataPath(), 7);
  const StereoFrame f = sim.renderStereo();
  const GrayView radiance = sim.lastRender(0).radiance();
  double s = 0.0;
  double s2 = 0.0;
  long n = 0;
  for (int y = 0; y < f.left.height(); ++y) {
    for (int x = 0; x < f.left.width(); ++x) {
      const int r = radiance.at(x, y);
      if (r < 20 || r > 235) continue;  // no clipping
      const double d = f.left(x, y) - r;
      s += d;
      s2 += d * d;
      ++n;
    }
  }
  const double mean = s / static_cast<double>(n);
  EXPECT_NEAR(mean, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(s2 / static_cast<double>(n) - mean * mean), 3.0,
              0.1);  // rounding adds 1/12
}

TEST(Simulator, TruthSaysWhenTheTargetIsHidden) {
  Simulator sim(scene(), options(), TargetSpec{"target", 0.0, 0.4}, DataPath(), 1);
  StereoFrame f = sim.renderStereo();
  ASSERT_TRUE(f.truth.left.visible.has_value());
  EXPECT_TRUE(*f.truth.left.visible);
  EXPECT_TRUE(*f.truth.right.visible);
  EXPECT_FALSE(sim.truth().left.visible.has_value());  // no rendering, no visibility
  // Move the rover so the wall stands between the cameras and the target.
  const Eigen::Vector3d wall = sim.world().features()[1].wMf().translation();
  const Eigen::Vector3d t = sim.target();
  // The rover 2.5 m behind the wall on the line target -> wall, the head on the target.
  Eigen::Vector3d dir = wall - t;
  dir.z() = 0.0;
  dir.normalize();
  sim.placeRover(wall.x() + 2.5 * dir.x(), wall.y() + 2.5 * dir.y(),
                 std::atan2(-dir.y(), -dir.x()));
  sim.pointHeadAt(t);
  f = sim.renderStereo();
  EXPECT_TRUE(f.truth.left.inImage);
  EXPECT_FALSE(*f.truth.left.visible);
}

TEST(Simulator, LightingGainOffsetDriftAndRightCameraGain) {
  SimulatorOptions o = options();
  o.cameras.noiseSigma = 0.0;
  o.lighting.gain = 0.8;
  o.lighting.offset = 10.0;
  o.lighting.gainDriftPerMin = 0.5;
  o.lighting.rightGain = 1.1;
  Simulator sim(scene(), o, TargetSpec{"target", 0.0, 0.4}, DataPath(), 1);
  StereoFrame f = sim.renderStereo();
  EXPECT_DOUBLE_EQ(f.truth.gainLeft, 0.8);
  EXPECT_DOUBLE_EQ(f.truth.gainRight, 0.8 * 1.1);
  const GrayView r0 = sim.lastRender(0).radiance();
  const int v = r0.at(100, 400);
  EXPECT_EQ(f.left(100, 400), static_cast<int>(std::floor(0.8 * v + 10.0 + 0.5)));
  sim.step(30.0);  // half a minute: gain * (1 + 0.5 * 0.5)
  f = sim.renderStereo();
  EXPECT_NEAR(f.truth.gainLeft, 0.8 * 1.25, 1e-12);
}

TEST(Simulator, RightCameraMisalignmentShowsInTheTruth) {
  SimulatorOptions o = options();
  o.cameras.rightVerticalDeg = 0.1;
  o.cameras.rightRollDeg = 0.5;
  Simulator sim(scene(), o, TargetSpec{"target", 0.0, 0.4}, DataPath(), 1);
  const Truth t = sim.truth();
  const CameraIntrinsics& cam = sim.rig().intrinsics();
  // The target is centred in the left image; the right camera's tilt lowers it by py tan(0.1 deg)
  // (roll about the optical axis hardly moves a point near the centre).
  EXPECT_NEAR(t.left.pixel.y, cam.v0, 0.5);  // encoder steps of 3 arcmin: up to py * 1.5' = 0.45 px
  EXPECT_NEAR(t.right.pixel.y - t.left.pixel.y, cam.py * std::tan(0.1 * kRadPerDeg), 0.3);
  SimulatorOptions bad = options();
  bad.cameras.rightRollDeg = 20.0;
  EXPECT_THROW(Simulator(scene(), bad, TargetSpec{"target", 0.0, 0.4}, DataPath(), 1),
               InvalidArgument);
}

// 1e-300 m texels rendered a black ground; infinite or absurd ones are typos too.
TEST(Material, TexelSizesOutsideATenthOfAMillimetreTo100MetresAreRefused) {
  for (const double texel : {1e-300, 5e-5, 101.0, std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()}) {
    Material m;
    m.texelSize = texel;
    EXPECT_THROW(m.validate(), InvalidArgument) << texel;
  }
  Material m;
  m.texelSize = 0.0025;
  EXPECT_NO_THROW(m.validate());
}

TEST(Simulator, UnknownTargetFeatureIsRefusedByName) {
  try {
    Simulator sim(scene(), options(), TargetSpec{"boulder", 0.0, 0.4}, DataPath(), 1);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'boulder'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("target, wall"), std::string::npos) << e.what();
  }
  try {
    Simulator sim(scene(), options(), TargetSpec{"target", 5.0, 0.4}, DataPath(), 1);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("not on the front"), std::string::npos) << e.what();
  }
}

TEST(Texture, MipLevelsAverageAndPackedWordsHoldTheNeighbours) {
  TextureSpec spec;
  spec.size = 64;
  spec.scale = 16;
  const GrayImage img = makeTextureImage(spec, DataPath());
  const MipTexture tex(img);
  EXPECT_EQ(tex.levels(), 7);  // 64 .. 1
  EXPECT_EQ(tex.width(6), 1);
  const GrayImage& l1 = tex.level(1);
  const int s = img(2, 4) + img(3, 4) + img(2, 5) + img(3, 5);
  EXPECT_EQ(l1(1, 2), (s + 2) / 4);
  const std::uint32_t w = tex.packed(0)[5 * 64 + 63];  // wraps to column 0
  EXPECT_EQ(w & 255U, img(63, 5));
  EXPECT_EQ((w >> 8) & 255U, img(0, 5));
  EXPECT_EQ((w >> 16) & 255U, img(63, 6));
  EXPECT_EQ(w >> 24, img(0, 6));
  // Bilinear at a texel centre is the texel; halfway between two texels their mean.
  EXPECT_DOUBLE_EQ(tex.sampleBilinear(10.5, 20.5, 0), img(10, 20));
  EXPECT_DOUBLE_EQ(tex.sampleBilinear(11.0, 20.5, 0), (img(10, 20) + img(11, 20)) / 2.0);
  EXPECT_THROW(MipTexture(GrayImage(48, 64)), SizeError);
}

TEST(Texture, SeamlessImagesMatchAcrossTheWrap) {
  // A gradient image has a hard seam when tiled; the seamless version does not.
  GrayImage g(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) g(x, y) = static_cast<std::uint8_t>(x * 3 + y);
  }
  const auto seam = [](const GrayImage& im) {
    double s = 0.0;
    for (int y = 0; y < 64; ++y) s += std::abs(im(63, y) - im(0, y));
    return s / 64;
  };
  const auto inner = [](const GrayImage& im) {
    double s = 0.0;
    for (int y = 0; y < 64; ++y) s += std::abs(im(31, y) - im(32, y));
    return s / 64;
  };
  const GrayImage t = makeSeamless(g);
  EXPECT_GT(seam(g), 150.0);
  EXPECT_LT(seam(t), 3.0 * inner(t) + 1.0);
}

}  // namespace
}  // namespace vsr::sim
