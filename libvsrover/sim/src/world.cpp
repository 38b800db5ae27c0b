// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/world.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "noise.h"
#include "random.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"

namespace vsr::sim {
namespace {

// A rock: paraboloid cap on the smooth ground, a short skirt below the rim, world-xy texture.
Mesh rockMesh(const Rock& r, const Terrain& terrain, int rings, int segments, double texelsPerMetre,
              int texture) {
  Mesh m;
  m.texture = texture;
  const auto add = [&](double x, double y, double z) {
    m.vertices.push_back(MeshVertex{static_cast<float>(x), static_cast<float>(y),
                                    static_cast<float>(z), static_cast<float>(x * texelsPerMetre),
                                    static_cast<float>(y * texelsPerMetre), 1.0F});
  };
  add(r.x, r.y, terrain.baseHeight(r.x, r.y) + r.height);
  for (int k = 1; k <= rings + 1; ++k) {
    const bool skirt = k == rings + 1;
    const double rr = skirt ? r.radius * 1.04 : r.radius * k / rings;
    for (int a = 0; a < segments; ++a) {
      const double phi = 2 * std::numbers::pi * a / segments;
      const double x = r.x + rr * std::cos(phi);
      const double y = r.y + rr * std::sin(phi);
      const double q = (rr * rr) / (r.radius * r.radius);
      const double z = terrain.baseHeight(x, y) + (skirt ? -0.02 : r.height * (1.0 - q));
      add(x, y, z);
    }
  }
  const auto seg = static_cast<std::uint32_t>(segments);
  for (std::uint32_t a = 0; a < seg; ++a) {
    m.indices.insert(m.indices.end(), {0U, 1 + a, 1 + (a + 1) % seg});
  }
  for (int k = 1; k <= rings; ++k) {
    const std::uint32_t in = 1 + static_cast<std::uint32_t>(k - 1) * seg;
    const std::uint32_t out = in + seg;
    for (std::uint32_t a = 0; a < seg; ++a) {
      const std::uint32_t b = (a + 1) % seg;
      m.indices.insert(m.indices.end(), {in + a, out + a, out + b, in + a, out + b, in + b});
    }
  }
  m.computeBounds();
  return m;
}

}  // namespace

void SceneLight::validate() const {
  if (!(sunElevationDeg >= 5.0 && sunElevationDeg <= 90.0)) {
    throw InvalidArgument("sun elevation_deg " + formatNumber(sunElevationDeg) +
                          " must be in [5, 90]");
  }
  if (!(ambient >= 0.0 && ambient <= 1.0)) {
    throw InvalidArgument("ambient " + formatNumber(ambient) + " must be in [0, 1]");
  }
  for (double v : {skyHorizon, skyZenith}) {
    if (!(v >= 0.0 && v <= 255.0))
      throw InvalidArgument("sky grey level " + formatNumber(v) + " must be in [0, 255]");
  }
  if (!std::isfinite(sunAzimuthDeg)) throw InvalidArgument("sun azimuth_deg must be finite");
}

Eigen::Vector3d SceneLight::sunDirection() const {
  const double az = sunAzimuthDeg * kRadPerDeg;
  const double el = sunElevationDeg * kRadPerDeg;
  return Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

void Material::validate() const {
  // A texel under 0.1 mm or over 100 m is a typo (1e-300 rendered a black ground).
  if (!(texelSize >= 1e-4 && texelSize <= 100.0))
    throw InvalidArgument("texel_m " + formatNumber(texelSize) + " must be in [0.0001, 100]");
  if (!(albedo >= 0.0 && albedo <= 3.0))
    throw InvalidArgument("albedo " + formatNumber(albedo) + " must be in [0, 3]");
  texture.validate();
}

WorldSpec::WorldSpec() {
  ground.texture.procedural = "fbm";
  ground.texture.scale = 64;
  ground.texture.highpass = 32;
  ground.texelSize = 0.004;
  rock.texture.procedural = "cells";
  rock.texture.scale = 32;
  rock.texture.seed = 7;
  rock.texelSize = 0.002;
  rock.albedo = 1.1;
}

void WorldSpec::validate() const {
  terrain.validate();
  try {
    ground.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("ground: ") + e.what());
  }
  try {
    rock.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("rock: ") + e.what());
  }
  if (!(albedoVariation >= 0.0 && albedoVariation < 1.0)) {
    throw InvalidArgument("albedo_variation " + formatNumber(albedoVariation) +
                          " must be in [0, 1)");
  }
  if (!(albedoWavelength > 0.0)) {
    throw InvalidArgument("albedo_wavelength " + formatNumber(albedoWavelength) + " must be > 0");
  }
  std::set<std::string> names;
  for (const FeatureSpec& f : features) {
    f.validate();
    if (!names.insert(f.name).second)
      throw InvalidArgument("feature name '" + f.name + "' is used twice");
  }
  light.validate();
}

World::World(const WorldSpec& spec, const DataPath& path, std::uint64_t seed)
    : spec_(spec), terrain_((spec.validate(), spec.terrain), seed) {
  groundTexture_ = addTexture(spec_.ground.texture, path);
  rockTexture_ = addTexture(spec_.rock.texture, path);
  const Eigen::Vector3d sun = spec_.light.sunDirection();
  const double ambient = spec_.light.ambient;

  // Ground shade per grid vertex.
  const int nx = terrain_.columns();
  const int ny = terrain_.rows();
  groundShade_.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  const std::uint64_t albedoSeed = detail::hashSeed(seed, 3000);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = terrain_.gridX(i);
      const double y = terrain_.gridY(j);
      const Eigen::Vector3d n = terrain_.baseNormal(x, y);
      const double lambert = std::max(0.0, n.dot(sun));
      const double var =
          1.0 + spec_.albedoVariation *
                    detail::fractalNoise3(albedoSeed, x, y, 0.0, spec_.albedoWavelength);
      groundShade_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                   static_cast<std::size_t>(i)] =
          static_cast<float>(spec_.ground.albedo * var * (ambient + (1.0 - ambient) * lambert));
    }
  }

  // Rocks.
  const double rockTexels = 1.0 / spec_.rock.texelSize;
  for (const Rock& r : terrain_.rocks()) {
    Mesh fine = rockMesh(r, terrain_, 4, 12, rockTexels, rockTexture_);
    Mesh coarse = rockMesh(r, terrain_, 2, 6, rockTexels, rockTexture_);
    fine.computeShade(sun, ambient, spec_.rock.albedo);
    coarse.computeShade(sun, ambient, spec_.rock.albedo);
    rockMeshes_.push_back(std::move(fine));
    rockMeshesCoarse_.push_back(std::move(coarse));
  }

  // Features.
  for (std::size_t k = 0; k < spec_.features.size(); ++k) {
    const FeatureSpec& f = spec_.features[k];
    const int tex = addTexture(f.texture, path);
    Feature feature(f, terrain_.baseHeight(f.x, f.y), tex, detail::hashSeed(seed, 4000 + k));
    feature.mesh().computeShade(sun, ambient, f.albedo);
    features_.push_back(std::move(feature));
  }
  visible_.assign(features_.size(), true);
}

int World::addTexture(const TextureSpec& spec, const DataPath& path) {
  for (std::size_t i = 0; i < textureSpecs_.size(); ++i) {
    if (textureSpecs_[i] == spec) return static_cast<int>(i);
  }
  textures_.emplace_back(makeTextureImage(spec, path));
  textureSpecs_.push_back(spec);
  return static_cast<int>(textures_.size() - 1);
}

int World::featureIndex(std::string_view name) const {
  for (std::size_t i = 0; i < features_.size(); ++i) {
    if (features_[i].name() == name) return static_cast<int>(i);
  }
  return -1;
}

void World::setFeatureVisible(int index, bool visible) {
  if (index < 0 || index >= static_cast<int>(features_.size())) {
    throw InvalidArgument("feature index " + std::to_string(index) + " out of range [0, " +
                          std::to_string(features_.size()) + ")");
  }
  visible_[static_cast<std::size_t>(index)] = visible;
}

bool World::featureVisible(int index) const {
  return index >= 0 && index < static_cast<int>(features_.size()) &&
         visible_[static_cast<std::size_t>(index)];
}

float World::groundShade(int i, int j) const {
  i = std::clamp(i, 0, terrain_.columns() - 1);
  j = std::clamp(j, 0, terrain_.rows() - 1);
  return groundShade_[static_cast<std::size_t>(j) * static_cast<std::size_t>(terrain_.columns()) +
                      static_cast<std::size_t>(i)];
}

}  // namespace vsr::sim
