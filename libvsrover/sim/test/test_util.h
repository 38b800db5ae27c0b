// SPDX-License-Identifier: GPL-2.0-or-later
// Small worlds for the sim tests (procedural textures only, so no data files are needed).
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "vsrover/core/data_path.h"
#include "vsrover/core/units.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/sim/world.h"

namespace vsr::sim::testing {

/// Flat terrain around the origin, procedural ground.
inline WorldSpec flatWorld(double size = 40.0) {
  WorldSpec w;
  w.terrain.originX = -size / 2;
  w.terrain.originY = -size / 2;
  w.terrain.sizeX = size;
  w.terrain.sizeY = size;
  w.terrain.spacing = 0.5;
  w.ground.texture.procedural = "fbm";
  w.ground.texture.size = 128;
  w.ground.texture.scale = 32;
  w.albedoVariation = 0.0;
  return w;
}

/// A patch facing -x (toward a camera at the origin) with a uniform ("flat") texture of grey
/// \p mean, centred at (x, y) with its centre at height zc.
inline FeatureSpec board(const std::string& name, double x, double y, double zc, double width,
                         double height, double mean) {
  FeatureSpec f;
  f.name = name;
  f.shape = FeatureSpec::Shape::kPatch;
  f.x = x;
  f.y = y;
  f.z = zc - height / 2;
  f.width = width;
  f.height = height;
  f.yawDeg = 180.0;
  f.texture.procedural = "flat";
  f.texture.size = 16;
  f.texture.scale = 8;
  f.texture.mean = mean;
  f.texture.contrast = 0.0;
  f.texelSize = width / 16;
  return f;
}

/// Camera pose (world <- camera) at \p centre looking along world +x, level, ViSP axes.
inline vpHomogeneousMatrix lookAlongX(const Eigen::Vector3d& centre) {
  vpHomogeneousMatrix wMc;
  const double R[3][3] = {{0, 0, 1}, {-1, 0, 0}, {0, -1, 0}};
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) wMc[i][j] = R[i][j];
    wMc[i][3] = centre[static_cast<long>(i)];
  }
  return wMc;
}

inline Eigen::Vector3d apply(const vpHomogeneousMatrix& m, const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  for (unsigned r = 0; r < 3; ++r)
    q[r] = m[r][0] * p.x() + m[r][1] * p.y() + m[r][2] * p.z() + m[r][3];
  return q;
}

inline Eigen::Vector3d origin(const vpHomogeneousMatrix& m) {
  return Eigen::Vector3d(m[0][3], m[1][3], m[2][3]);
}

/// Simulator options with noise-free, latency-free, continuous (unstepped) hardware.
inline SimulatorOptions idealOptions() {
  SimulatorOptions o;
  o.cameras.noiseSigma = 0.0;
  o.drive.latency = 0.0;
  o.head.latency = 0.0;
  o.head.resolutionArcmin = 0.0;
  o.start.fixateTarget = false;
  o.start.tiltDeg = 0.0;
  return o;
}

}  // namespace vsr::sim::testing
