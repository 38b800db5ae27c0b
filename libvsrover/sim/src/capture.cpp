// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/capture.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include <visp3/core/vpImage.h>
#include <visp3/io/vpImageIo.h>

#include "random.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"
#include "vsrover/report/files.h"
#include "vsrover/report/png.h"

namespace vsr::sim {
namespace {

Eigen::Vector3d origin(const vpHomogeneousMatrix& m) {
  return Eigen::Vector3d(m[0][3], m[1][3], m[2][3]);
}

Eigen::Vector3d apply(const vpHomogeneousMatrix& m, const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  for (unsigned r = 0; r < 3; ++r)
    q[r] = m[r][0] * p.x() + m[r][1] * p.y() + m[r][2] * p.z() + m[r][3];
  return q;
}

void writeImage(const std::filesystem::path& file, const GrayImage& img, const std::string& format,
                int quality) {
  if (format == "png") {
    report::saveGray(file, img);
    return;
  }
  vpImage<unsigned char> I(static_cast<unsigned>(img.height()), static_cast<unsigned>(img.width()));
  std::copy(img.data(), img.data() + img.size().area(), I.bitmap);
  try {
    vpImageIo::writeJPEG(I, file.string(), vpImageIo::IO_DEFAULT_BACKEND, quality);
  } catch (const std::exception& e) {
    throw IoError("cannot write image '" + file.string() + "': " + e.what());
  }
}

}  // namespace

void CaptureOptions::validate() const {
  if (targets < 2 || targets > 100)
    throw InvalidArgument("capture targets " + std::to_string(targets) + " must be in [2, 100]");
  if (!(nearest >= 0.5))
    throw InvalidArgument("capture nearest distance " + formatNumber(nearest) +
                          " m must be >= 0.5");
  if (!(farthest > nearest && farthest < 50.0)) {
    throw InvalidArgument("capture farthest distance " + formatNumber(farthest) +
                          " m must be in (nearest=" + formatNumber(nearest) + ", 50)");
  }
  if (distantTargets < 0 || distantTargets > 10) {
    throw InvalidArgument("capture distant targets " + std::to_string(distantTargets) +
                          " must be in [0, 10]");
  }
  if (!(distantDistance >= 50.0 && distantDistance <= 2000.0)) {
    throw InvalidArgument("capture distant distance " + formatNumber(distantDistance) +
                          " m must be in [50, 2000]");
  }
  if (!(maxOffsetPixels >= 0.0 && maxOffsetPixels <= 200.0)) {
    throw InvalidArgument("capture max offset " + formatNumber(maxOffsetPixels) +
                          " px must be in [0, 200]");
  }
  if (jpegQuality < 50 || jpegQuality > 100) {
    throw InvalidArgument("capture JPEG quality " + std::to_string(jpegQuality) +
                          " must be in [50, 100]");
  }
  if (imageFormat != "png" && imageFormat != "jpg") {
    throw InvalidArgument("capture image format '" + imageFormat + "' must be png or jpg");
  }
}

std::vector<CaptureTarget> writeCaptureSet(const std::filesystem::path& dir,
                                           const CaptureOptions& capture,
                                           const SimulatorOptions& options, const DataPath& path) {
  capture.validate();
  options.validate();
  std::vector<double> distances;
  distances.reserve(static_cast<std::size_t>(capture.targets) +
                    static_cast<std::size_t>(capture.distantTargets));
  for (int i = 0; i < capture.targets; ++i) {
    distances.push_back(capture.nearest * std::pow(capture.farthest / capture.nearest,
                                                   static_cast<double>(i) / (capture.targets - 1)));
  }
  for (int i = 0; i < capture.distantTargets; ++i)
    distances.push_back(capture.distantDistance * std::pow(1.5, i));
  const double dmax = distances.back();

  // Geometry of the rover at the origin of a flat range (for placing the boards).
  SimulatorOptions o = options;
  o.start = StartPose{};
  o.start.fixateTarget = false;
  TerrainOptions flat;
  flat.spacing = 2.0;
  flat.originX = -10.0;
  flat.sizeX = dmax * 1.1 + 30.0;
  flat.sizeY = 2.0 * (dmax * 0.35 + 20.0);
  flat.originY = -flat.sizeY / 2;
  const Terrain terrain(flat, capture.seed);
  const ChassisState chassis = settleChassis(terrain, o.drive, 0.0, 0.0, 0.0);
  const vpHomogeneousMatrix wMb = chassis.wMb();
  const PanTiltUnit head(o.head);
  const StereoRig rig(o.cameras);

  WorldSpec world;
  world.terrain = flat;
  world.ground.texture.procedural = "fbm";
  world.ground.texture.seed = capture.seed + 11;
  world.ground.texelSize = 0.006;
  // Natural, non-repeating textures (a periodic one, like skimage's brick, gives false stereo
  // matches one period off).
  const char* files[4] = {"gravel.png", "moon.png", "grass.png", ""};
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const double d = distances[i];
    const double az = (static_cast<double>(static_cast<int>(i % 5)) - 2.0) * 8.0 * kRadPerDeg;
    FeatureSpec f;
    const bool distant = d >= 50.0;
    f.name = distant ? "far" + std::to_string(i - static_cast<std::size_t>(capture.targets) + 1)
                     : (i + 1 < 10 ? "t0" : "t") + std::to_string(i + 1);
    f.shape = FeatureSpec::Shape::kPatch;
    f.width =
        std::max(0.9, 0.16 * d);  // >= 160 + 35 px at 128x120 correlation (docs/calibration.md)
    f.height = 0.75 * f.width;
    f.z = std::max(0.0, 1.0 - f.height / 2);
    f.texture.file = files[i % 4];
    if (f.texture.file.empty()) {
      f.texture.procedural = "cells";
      f.texture.scale = 32;
      f.texture.seed = capture.seed * 100 + i;
    }
    f.texture.contrast = 1.2;
    f.texelSize = f.width / 512.0 * 1.3;
    f.yawDeg = az / kRadPerDeg + 180.0;
    // Place the board so its centre is at distance d from the left camera pointed at it.
    const double zc = f.z + f.height / 2;
    double r = d;
    Eigen::Vector3d P;
    for (int it = 0; it < 20; ++it) {
      P = Eigen::Vector3d(r * std::cos(az), r * std::sin(az), zc);
      const auto [pan, tilt] = centreAngles(wMb, head, rig, P);
      const Eigen::Vector3d C = origin(wMb * head.bMh(pan, tilt) * rig.hMcLeft());
      const double err = d - (P - C).norm();
      r += err;
      if (std::abs(err) < 1e-7) break;
    }
    f.x = P.x();
    f.y = P.y();
    world.features.push_back(f);
    points.push_back(P);
  }

  Simulator sim(world, o, TargetSpec{world.features[0].name, 0.0, world.features[0].height / 2},
                path, capture.seed);
  std::filesystem::create_directories(dir);
  detail::Rng rng(detail::hashSeed(capture.seed, 0xCA1));
  const CameraIntrinsics& cam = rig.intrinsics();
  std::vector<CaptureTarget> out;
  StereoFrame frame;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    for (std::size_t j = 0; j < distances.size(); ++j) {
      sim.world().setFeatureVisible(static_cast<int>(j), i == j);
    }
    const Feature& f = sim.world().features()[i];
    const Eigen::Vector3d P = *f.frontSurfacePoint(0.0, f.spec().height / 2);
    const auto [pan, tilt] = sim.headAnglesFor(P);
    // Point a little off the target, so it is not always at the image centre.
    const double ox = rng.uniform(-1.0, 1.0) * capture.maxOffsetPixels;
    const double oy = rng.uniform(-1.0, 1.0) * capture.maxOffsetPixels;
    sim.setHeadAngles(pan + ox / cam.px, tilt + oy / cam.py);
    sim.step(0.5);  // let the head settle (rate limit, latency)
    sim.renderStereo(frame);
    CaptureTarget t;
    t.name = f.name();
    t.left = t.name + "_left." + capture.imageFormat;
    t.right = t.name + "_right." + capture.imageFormat;
    const Eigen::Vector3d pl = apply(frame.truth.wMcLeft.inverse(), P);
    const Eigen::Vector3d pr = apply(frame.truth.wMcRight.inverse(), P);
    t.pixel = *cam.project(pl);
    t.distance = (P - origin(frame.truth.wMcLeft)).norm();
    t.disparity = t.pixel.x - cam.project(pr)->x;
    if (!cam.inImage(t.pixel)) {
      throw InvalidArgument("capture target " + t.name + " fell outside the image at pixel (" +
                            formatNumber(t.pixel.x) + ", " + formatNumber(t.pixel.y) + ")");
    }
    writeImage(dir / t.left, frame.left, capture.imageFormat, capture.jpegQuality);
    writeImage(dir / t.right, frame.right, capture.imageFormat, capture.jpegQuality);
    out.push_back(t);
  }

  const std::filesystem::path manifest = dir / "manifest.yaml";
  std::ostringstream m;  // written at once below, atomically (report::writeTextFile())
  const StereoOptions& c = o.cameras;
  std::string desc = capture.description;
  if (desc.empty()) {
    desc = "Simulated capture (vsr-sim capture-calibration): " + std::to_string(capture.targets) +
           " textured boards from " + formatNumber(capture.nearest) + " to " +
           formatNumber(capture.farthest) + " m and " + std::to_string(capture.distantTargets) +
           " distant, seed " + std::to_string(capture.seed) + "; right camera roll " +
           formatNumber(c.rightRollDeg) + " deg, vertical " + formatNumber(c.rightVerticalDeg) +
           " deg, noise sigma " + formatNumber(c.noiseSigma);
  }
  m << "format: vsrover-capture-1\n";
  for (char& ch : desc) {
    if (ch == '"' || ch == '\\' || ch == '\n') ch = ' ';
  }
  m << "description: \"" << desc << "\"\n";
  m << "image_size: [" << c.width << ", " << c.height << "]\n";
  m << "camera: {baseline_m: " << formatNumber(c.baseline)
    << ", hfov_deg: " << formatNumber(c.hfovDeg) << ", vfov_deg: " << formatNumber(c.vfovDeg)
    << "}   # informative\n";
  m << "targets:\n";
  for (const CaptureTarget& t : out) {
    m << "  - name: " << t.name << "\n";
    m << "    left: " << t.left << "\n";
    m << "    right: " << t.right << "\n";
    m << "    pixel: [" << formatFixed(t.pixel.x, 3) << ", " << formatFixed(t.pixel.y, 3) << "]\n";
    m << "    distance_m: " << formatFixed(t.distance, 4) << "    # true disparity "
      << formatFixed(t.disparity, 3) << " px\n";
  }
  report::writeTextFile(manifest, m.str());
  return out;
}

}  // namespace vsr::sim
