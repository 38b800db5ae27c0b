// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/feature.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "noise.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"

namespace vsr::sim {
namespace {

int cellsFor(double length, double cell, int lo, int hi) {
  return std::clamp(static_cast<int>(std::ceil(length / cell)), lo, hi);
}

// Relief displacement at local point p (metres), tapered by `window` in [0, 1].
double reliefAt(const FeatureSpec& s, std::uint64_t seed, const Eigen::Vector3d& p, double window) {
  if (s.relief <= 0.0) return 0.0;
  return s.relief * window * detail::fractalNoise3(seed, p.x(), p.y(), p.z(), s.reliefScale);
}

// One flat face of a box or patch: centre c, outward normal n, "up" on the face, sizes w x h.
void addFace(Mesh& m, const FeatureSpec& s, std::uint64_t seed, const Eigen::Vector3d& c,
             const Eigen::Vector3d& n, const Eigen::Vector3d& up, double w, double h,
             double sOffset, bool taper) {
  const Eigen::Vector3d right = up.cross(n);
  const double inv = 1.0 / s.texelSize;
  const int nu = cellsFor(h, 0.1, 2, 32);
  const int nv = cellsFor(w, 0.1, 2, 32);
  m.addGrid(
      nu, nv,
      [&](double u, double v) {
        const Eigen::Vector3d p = c + (v - 0.5) * w * right + (0.5 - u) * h * up;
        const double window = taper ? std::min(1.0, 16.0 * u * (1 - u) * v * (1 - v)) : 1.0;
        return Eigen::Vector3d(p + reliefAt(s, seed, p, window) * n);
      },
      [&](double u, double v) { return Eigen::Vector2d(sOffset + v * w * inv, u * h * inv); });
}

void addDome(Mesh& m, const FeatureSpec& s, std::uint64_t seed) {
  const double a = s.depth / 2;
  const double b = s.width / 2;
  const double c = s.height;
  const double inv = 1.0 / s.texelSize;
  const double meanR = (a + b) / 2;
  const double thetaMax = std::numbers::pi / 2 + 0.12;  // a little below the ground
  m.addGrid(
      10, 32,
      [&](double u, double v) {
        const double th = u * thetaMax;
        const double ph = -std::numbers::pi + 2 * std::numbers::pi * v;
        const Eigen::Vector3d p(a * std::sin(th) * std::cos(ph), b * std::sin(th) * std::sin(ph),
                                c * std::cos(th));
        // Outward normal of the ellipsoid.
        const Eigen::Vector3d n =
            Eigen::Vector3d(p.x() / (a * a), p.y() / (b * b), p.z() / (c * c)).normalized();
        return Eigen::Vector3d(p + reliefAt(s, seed, p, 1.0) * n);
      },
      [&](double u, double v) {
        return Eigen::Vector2d((v - 0.5) * 2 * std::numbers::pi * meanR * inv,
                               u * thetaMax * meanR * inv);
      });
}

}  // namespace

const char* shapeName(FeatureSpec::Shape shape) {
  switch (shape) {
    case FeatureSpec::Shape::kPatch: return "patch";
    case FeatureSpec::Shape::kBox: return "box";
    case FeatureSpec::Shape::kDome: return "dome";
  }
  return "?";
}

void FeatureSpec::validate() const {
  const std::string who = "feature '" + name + "': ";
  if (name.empty()) throw InvalidArgument("feature name must not be empty");
  if (!(width > 0.0) || !(height > 0.0) || !(depth > 0.0)) {
    throw InvalidArgument(who + "size (width " + formatNumber(width) + ", height " +
                          formatNumber(height) + ", depth " + formatNumber(depth) +
                          ") must be positive");
  }
  if (!(relief >= 0.0))
    throw InvalidArgument(who + "relief " + formatNumber(relief) + " must be >= 0");
  if (!(reliefScale > 0.0))
    throw InvalidArgument(who + "relief_scale " + formatNumber(reliefScale) + " must be > 0");
  if (!(texelSize >= 1e-4 && texelSize <= 100.0))
    throw InvalidArgument(who + "texel_m " + formatNumber(texelSize) + " must be in [0.0001, 100]");
  if (!(albedo >= 0.0 && albedo <= 3.0))
    throw InvalidArgument(who + "albedo " + formatNumber(albedo) + " must be in [0, 3]");
  if (!(std::abs(tiltDeg) <= 90.0))
    throw InvalidArgument(who + "tilt_deg " + formatNumber(tiltDeg) + " must be in [-90, 90]");
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(yawDeg)) {
    throw InvalidArgument(who + "position and yaw must be finite");
  }
  try {
    texture.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(who + e.what());
  }
}

Feature::Feature(const FeatureSpec& spec, double groundZ, int texture, std::uint64_t seed)
    : spec_(spec) {
  spec_.validate();
  wMf_ = Eigen::Translation3d(spec.x, spec.y, groundZ + spec.z) *
         Eigen::AngleAxisd(spec.yawDeg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-spec.tiltDeg * kRadPerDeg, Eigen::Vector3d::UnitY());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
  const double w = spec.width;
  const double h = spec.height;
  const double d = spec.depth;
  switch (spec.shape) {
    case FeatureSpec::Shape::kPatch:
      addFace(mesh_, spec, seed, Eigen::Vector3d(0, 0, h / 2), X, Z, w, h, 0.0, false);
      break;
    case FeatureSpec::Shape::kBox: {
      const double off = 257.0;  // texels between faces, so faces do not repeat each other
      addFace(mesh_, spec, seed, Eigen::Vector3d(d / 2, 0, h / 2), X, Z, w, h, 0.0, true);
      addFace(mesh_, spec, seed, Eigen::Vector3d(-d / 2, 0, h / 2), -X, Z, w, h, off, true);
      addFace(mesh_, spec, seed, Eigen::Vector3d(0, w / 2, h / 2), Y, Z, d, h, 2 * off, true);
      addFace(mesh_, spec, seed, Eigen::Vector3d(0, -w / 2, h / 2), -Y, Z, d, h, 3 * off, true);
      addFace(mesh_, spec, seed, Eigen::Vector3d(0, 0, h), Z, -X, w, d, 4 * off, true);
      break;
    }
    case FeatureSpec::Shape::kDome: addDome(mesh_, spec, seed); break;
  }
  for (MeshVertex& v : mesh_.vertices) {
    const Eigen::Vector3d p = wMf_ * Eigen::Vector3d(v.x, v.y, v.z);
    v.x = static_cast<float>(p.x());
    v.y = static_cast<float>(p.y());
    v.z = static_cast<float>(p.z());
  }
  mesh_.texture = texture;
  mesh_.twoSided = spec.shape == FeatureSpec::Shape::kPatch;
  mesh_.computeBounds();
}

std::optional<Eigen::Vector3d> Feature::frontSurfacePoint(double localY, double localZ) const {
  const double far = spec_.depth + spec_.width + spec_.height + 10.0;
  const Eigen::Vector3d o = wMf_ * Eigen::Vector3d(far, localY, localZ);
  const Eigen::Vector3d dir = wMf_.linear() * Eigen::Vector3d(-1, 0, 0);
  const std::optional<double> t = intersectRay(mesh_, o, dir);
  if (!t) return std::nullopt;
  return Eigen::Vector3d(o + *t * dir);
}

std::optional<double> intersectRay(const Mesh& mesh, const Eigen::Vector3d& o,
                                   const Eigen::Vector3d& d) {
  std::optional<double> best;
  const auto vert = [&](std::uint32_t i) {
    const MeshVertex& v = mesh.vertices[i];
    return Eigen::Vector3d(v.x, v.y, v.z);
  };
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const Eigen::Vector3d a = vert(mesh.indices[k]);
    const Eigen::Vector3d e1 = vert(mesh.indices[k + 1]) - a;
    const Eigen::Vector3d e2 = vert(mesh.indices[k + 2]) - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(q) * inv;
    if (t > 1e-9 && (!best || t < *best)) best = t;
  }
  return best;
}

void Mesh::computeBounds() {
  if (vertices.empty()) {
    centre.setZero();
    radius = 0.0F;
    return;
  }
  Eigen::Vector3f lo(vertices[0].x, vertices[0].y, vertices[0].z);
  Eigen::Vector3f hi = lo;
  for (const MeshVertex& v : vertices) {
    const Eigen::Vector3f p(v.x, v.y, v.z);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  centre = (lo + hi) / 2.0F;
  float r = 0.0F;
  for (const MeshVertex& v : vertices)
    r = std::max(r, (Eigen::Vector3f(v.x, v.y, v.z) - centre).norm());
  radius = r;
}

void Mesh::computeShade(const Eigen::Vector3d& sun, double ambient, double albedo) {
  std::vector<Eigen::Vector3d> normals(vertices.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k + 2 < indices.size(); k += 3) {
    const MeshVertex& a = vertices[indices[k]];
    const MeshVertex& b = vertices[indices[k + 1]];
    const MeshVertex& c = vertices[indices[k + 2]];
    const Eigen::Vector3d e1(b.x - a.x, b.y - a.y, b.z - a.z);
    const Eigen::Vector3d e2(c.x - a.x, c.y - a.y, c.z - a.z);
    const Eigen::Vector3d n = e1.cross(e2);  // length = twice the area
    for (int i = 0; i < 3; ++i) normals[indices[k + static_cast<std::size_t>(i)]] += n;
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const double len = normals[i].norm();
    double lambert = 0.0;
    if (len > 0.0) {
      const double c = normals[i].dot(sun) / len;
      lambert = twoSided ? std::abs(c) : std::max(0.0, c);
    }
    vertices[i].shade = static_cast<float>(albedo * (ambient + (1.0 - ambient) * lambert));
  }
}

}  // namespace vsr::sim
