// SPDX-License-Identifier: GPL-2.0-or-later
// The renderer: coverage against ViSP's projection, z-buffer, identical pixels from every span
// kernel, no cracks between terrain levels of detail, and texture filtering (aliasing measured
// against a 4x supersampled rendering).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <visp3/core/vpMeterPixelConversion.h>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/sim/renderer.h"

namespace vsr::sim {
namespace {

using testing::board;
using testing::flatWorld;
using testing::lookAlongX;

const CameraIntrinsics& cam640() {
  static const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 28.0, 26.0);
  return cam;
}

// Full ambient light (shade 1 everywhere), flat grey ground, so pixel values are texture values.
WorldSpec plainWorld() {
  WorldSpec w = flatWorld(60.0);
  w.light.ambient = 1.0;
  w.ground.texture.procedural = "flat";
  w.ground.texture.size = 16;
  w.ground.texture.scale = 8;
  w.ground.texture.mean = 100;
  w.ground.texture.contrast = 0.0;
  w.ground.texture.highpass = 0;
  return w;
}

TEST(Render, CoverageFollowsViSPProjectionOfTheEdges) {
  WorldSpec w = plainWorld();
  w.features.push_back(board("bright", 6.0, 0.4, 1.7, 0.3, 0.2, 250.0));
  w.features.push_back(board("back", 12.0, 0.0, 1.5, 20.0, 10.0, 20.0));
  const World world(w, DataPath(), 1);
  Renderer renderer(world);
  RenderTarget target;
  const vpHomogeneousMatrix wMc = lookAlongX(Eigen::Vector3d(0.0, 0.0, 1.5));
  renderer.render(wMc.inverse(), cam640(), target);
  // The board's corners in the camera frame: x = -y_world, y = -(z - 1.5), z = 6.
  const vpCameraParameters cam = cam640().visp();
  double uL = 0, uR = 0, vT = 0, vB = 0, tmp = 0;
  vpMeterPixelConversion::convertPoint(cam, -(0.4 + 0.15) / 6.0, -(1.8 - 1.5) / 6.0, uL, vT);
  vpMeterPixelConversion::convertPoint(cam, -(0.4 - 0.15) / 6.0, -(1.6 - 1.5) / 6.0, uR, vB);
  (void)tmp;
  // Pixel centres (c, r) with uL <= c < uR and vT <= r < vB are the board's, none else.
  int mismatches = 0;
  int inside = 0;
  for (int r = 0; r < cam640().height; ++r) {
    for (int c = 0; c < cam640().width; ++c) {
      const bool expected = c >= uL && c < uR && r >= vT && r < vB;
      const bool bright = target.radiance().at(c, r) > 225;
      mismatches += expected != bright ? 1 : 0;
      inside += expected ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 400);
  EXPECT_EQ(mismatches, 0);
  // Depth of the board: Z = 6 m; of the backdrop: 12 m; sky where nothing is drawn.
  const int cx = static_cast<int>((uL + uR) / 2);
  const int cy = static_cast<int>((vT + vB) / 2);
  EXPECT_NEAR(target.depth(cx, cy), 6.0, 1e-4);
  EXPECT_NEAR(target.depth(10, 10), 12.0, 1e-3);
  EXPECT_EQ(target.radiance().at(cx, cy), 250);
}

TEST(Render, NearQuadOccludesFarQuadWhateverTheDrawingOrder) {
  for (const bool nearFirst : {true, false}) {
    WorldSpec w = plainWorld();
    const FeatureSpec nearBoard = board("near", 4.0, 0.2, 1.5, 0.8, 0.8, 240.0);
    const FeatureSpec farBoard = board("far", 8.0, 0.0, 1.5, 2.0, 2.0, 60.0);
    w.features.push_back(nearFirst ? nearBoard : farBoard);
    w.features.push_back(nearFirst ? farBoard : nearBoard);
    const World world(w, DataPath(), 1);
    Renderer renderer(world);
    RenderTarget target;
    renderer.render(lookAlongX(Eigen::Vector3d(0.0, 0.0, 1.5)).inverse(), cam640(), target);
    // Centre of the near board (world y = 0.2 -> camera x = -0.2).
    const int nx = static_cast<int>(std::lround(cam640().u0 - cam640().px * 0.2 / 4.0));
    const int ny = static_cast<int>(std::lround(cam640().v0));
    EXPECT_EQ(target.radiance().at(nx, ny), 240) << "near first: " << nearFirst;
    EXPECT_NEAR(target.depth(nx, ny), 4.0, 1e-4);
    // A point of the far board beside the near one (world y = -0.6).
    const int fx = static_cast<int>(std::lround(cam640().u0 + cam640().px * 0.6 / 8.0));
    EXPECT_EQ(target.radiance().at(fx, ny), 60) << "near first: " << nearFirst;
    EXPECT_NEAR(target.depth(fx, ny), 8.0, 1e-3);
  }
}

// A busy scene: rolling terrain, rocks, boxes, domes, oblique patches, trilinear filtering.
WorldSpec busyWorld() {
  WorldSpec w = flatWorld(80.0);
  w.terrain.spacing = 0.25;
  TerrainComponent roll;
  roll.amplitude = 0.3;
  roll.wavelength = 8.0;
  w.terrain.components.push_back(roll);
  w.terrain.randomRocks.density = 0.2;
  w.ground.texture.scale = 8;
  w.ground.texture.octaves = 6;
  w.ground.texelSize = 0.003;
  FeatureSpec box;
  box.name = "box";
  box.shape = FeatureSpec::Shape::kBox;
  box.x = 7.0;
  box.y = 1.0;
  box.yawDeg = 160.0;
  box.width = 2.0;
  box.depth = 1.0;
  box.height = 0.7;
  box.relief = 0.05;
  box.texture.procedural = "cells";
  box.texture.size = 256;
  box.texture.scale = 32;
  w.features.push_back(box);
  FeatureSpec dome = box;
  dome.name = "dome";
  dome.shape = FeatureSpec::Shape::kDome;
  dome.x = 5.0;
  dome.y = -1.5;
  dome.texture.procedural = "fbm";
  w.features.push_back(dome);
  FeatureSpec patch = board("patch", 10.0, -0.5, 1.0, 2.0, 1.5, 128.0);
  patch.texture.contrast = 1.0;
  patch.texture.procedural = "stripes";
  patch.texture.size = 128;
  patch.texture.scale = 16;
  patch.tiltDeg = 30.0;
  patch.yawDeg = 200.0;
  w.features.push_back(patch);
  return w;
}

vpHomogeneousMatrix tiltedCamera(double height, double tiltDownDeg, double yawDeg) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yawDeg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(tiltDownDeg * kRadPerDeg, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  Eigen::Matrix3d base;
  base << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera axes of a camera looking along +x
  const Eigen::Matrix3d wRc = R * base;
  vpHomogeneousMatrix wMc;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) wMc[i][j] = wRc(i, j);
  }
  wMc[2][3] = height;
  return wMc;
}

TEST(Render, EveryKernelGivesTheSamePixels) {
  const World world(busyWorld(), DataPath(), 3);
  std::vector<RasterKernel> kernels{RasterKernel::kScalar};
  if (rasterKernelAvailable(RasterKernel::kAvx2)) kernels.push_back(RasterKernel::kAvx2);
  if (rasterKernelAvailable(RasterKernel::kAvx512)) kernels.push_back(RasterKernel::kAvx512);
  // Only the kernels this CPU runs are compared: say which.
  std::string compared;
  for (RasterKernel k : kernels)
    compared += (compared.empty() ? "" : ",") + std::string(rasterKernelName(k));
  RecordProperty("raster_kernels_compared", compared);
  std::printf("raster kernels compared: %s (of scalar,avx2,avx512)\n", compared.c_str());
  for (const RenderOptions::Filter filter :
       {RenderOptions::Filter::kTrilinear, RenderOptions::Filter::kBilinear,
        RenderOptions::Filter::kNearest}) {
    std::vector<RenderTarget> out(kernels.size());
    for (std::size_t k = 0; k < kernels.size(); ++k) {
      RenderOptions o;
      o.kernel = kernels[k];
      o.filter = filter;
      Renderer renderer(world, o);
      EXPECT_EQ(renderer.kernel(), kernels[k]);
      renderer.render(tiltedCamera(1.5, 8.0, 5.0).inverse(), cam640(), out[k]);
      EXPECT_GT(renderer.stats().trianglesDrawn, 500);
    }
    for (std::size_t k = 1; k < kernels.size(); ++k) {
      int diff = 0;
      for (int r = 0; r < cam640().height; ++r) {
        for (int c = 0; c < cam640().width; ++c) {
          diff += out[k].radiance().at(c, r) != out[0].radiance().at(c, r) ||
                          out[k].inverseDepth(c, r) != out[0].inverseDepth(c, r)
                      ? 1
                      : 0;
        }
      }
      EXPECT_EQ(diff, 0) << rasterKernelName(kernels[k]) << " vs scalar";
    }
  }
}

TEST(Render, TerrainLevelsOfDetailLeaveNoCracks) {
  WorldSpec w = busyWorld();
  w.features.clear();
  w.terrain.randomRocks.density = 0.0;
  w.terrain.sizeX = 240.0;
  w.terrain.sizeY = 240.0;
  w.terrain.originX = -120.0;
  w.terrain.originY = -120.0;
  w.terrain.spacing = 0.5;
  w.terrain.components[0].amplitude = 1.0;
  w.terrain.components[0].wavelength = 25.0;
  const World world(w, DataPath(), 5);
  Renderer renderer(world);
  RenderTarget target;
  int columnsChecked = 0;
  for (const double yaw : {0.0, 33.0, 71.0, 140.0}) {
    renderer.render(tiltedCamera(world.terrain().baseHeight(0, 0) + 2.0, 6.0, yaw).inverse(),
                    cam640(), target);
    for (int c = 0; c < cam640().width; ++c) {
      int r = 0;
      while (r < cam640().height && target.inverseDepth(c, r) == 0.0F) ++r;
      if (r >= cam640().height) continue;
      ++columnsChecked;
      for (; r < cam640().height; ++r) {
        ASSERT_GT(target.inverseDepth(c, r), 0.0F)
            << "hole at (" << c << ", " << r << ") yaw " << yaw;
      }
    }
  }
  EXPECT_GT(columnsChecked, 2000);
}

// Mean of each 4x4 block (the low frequencies a subsampling correlator sees).
std::vector<double> blocks(GrayView img, int factor) {
  const int W = img.width() / factor;
  const int H = img.height() / factor;
  std::vector<double> out(static_cast<std::size_t>(W) * static_cast<std::size_t>(H));
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      double s = 0.0;
      for (int j = 0; j < factor; ++j) {
        for (int i = 0; i < factor; ++i) s += img.at(x * factor + i, y * factor + j);
      }
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x)] =
          s / (factor * factor);
    }
  }
  return out;
}

double rms(const std::vector<double>& a, const std::vector<double>& b, std::size_t from) {
  double s = 0.0;
  for (std::size_t i = from; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size() - from));
}

TEST(Render, MipMappingKeepsAliasingFarBelowPointSampling) {
  // Ground of fine noise (2 mm texels, features down to 1 texel) seen obliquely, so the texture
  // is minified up to ~20x; reference: the same view at 4x resolution, box-averaged.
  WorldSpec w = flatWorld(200.0);
  w.terrain.originX = -10.0;
  w.ground.texture.size = 512;
  w.ground.texture.scale = 8;
  w.ground.texture.octaves = 4;
  w.ground.texelSize = 0.002;
  w.light.ambient = 1.0;
  const World world(w, DataPath(), 1);
  const vpHomogeneousMatrix cMw = tiltedCamera(1.5, 12.0, 0.0).inverse();
  const auto renderWith = [&](RenderOptions::Filter f, const CameraIntrinsics& cam) {
    RenderOptions o;
    o.filter = f;
    Renderer renderer(world, o);
    RenderTarget t;
    renderer.render(cMw, cam, t);
    GrayImage img(cam.width, cam.height);
    for (int r = 0; r < cam.height; ++r) {
      for (int c = 0; c < cam.width; ++c) img(c, r) = t.radiance().at(c, r);
    }
    return img;
  };
  const CameraIntrinsics big = CameraIntrinsics::fromFov(2560, 1920, 28.0, 26.0);
  const GrayImage ref4 = renderWith(RenderOptions::Filter::kTrilinear, big);
  const GrayImage tri = renderWith(RenderOptions::Filter::kTrilinear, cam640());
  const GrayImage bil = renderWith(RenderOptions::Filter::kBilinear, cam640());
  const GrayImage pt = renderWith(RenderOptions::Filter::kNearest, cam640());
  // Compare 5x4-ish low-pass versions (4x4 blocks of the 640x480 images; 16x16 of the reference).
  const std::vector<double> ref = blocks(view(ref4), 16);
  const std::vector<double> lowTri = blocks(view(tri), 4);
  const std::vector<double> lowBil = blocks(view(bil), 4);
  const std::vector<double> lowPt = blocks(view(pt), 4);
  // Skip the sky: the horizon lies above the 4x4-block row 40 (tilt 12 deg down).
  const std::size_t from = std::size_t{40} * 160;
  const double eTri = rms(lowTri, ref, from);
  const double eBil = rms(lowBil, ref, from);
  const double ePt = rms(lowPt, ref, from);
  RecordProperty("rms_trilinear", std::to_string(eTri));
  RecordProperty("rms_bilinear", std::to_string(eBil));
  RecordProperty("rms_nearest", std::to_string(ePt));
  std::printf(
      "low-pass RMS error vs 4x supersampled: trilinear %.2f, bilinear %.2f, point %.2f grey "
      "levels\n",
      eTri, eBil, ePt);
  // Measured on the default settings: trilinear 3.1, bilinear 3.3, point sampling 8.5 (isotropic
  // filtering, max_anisotropy 1, blurs the oblique ground: 6.0; max_anisotropy 4 aliases: 4.9).
  EXPECT_LT(eTri, 0.5 * ePt);
  EXPECT_LT(eBil, 0.6 * ePt);
  EXPECT_LT(eTri, 4.0);
}

}  // namespace
}  // namespace vsr::sim
