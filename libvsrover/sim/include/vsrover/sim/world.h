// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The simulated world: terrain with rocks, features, textures and the sun. Built once from a
/// WorldSpec (normally read from a scenario file, see scenario.h); immutable except for which
/// features are shown.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "vsrover/core/data_path.h"
#include "vsrover/sim/feature.h"
#include "vsrover/sim/mesh.h"
#include "vsrover/sim/terrain.h"
#include "vsrover/sim/texture.h"

namespace vsr::sim {

/// Static light of the scene (the per-frame camera gain and offset are in LightingOptions,
/// simulator.h).
struct SceneLight {
  double sunAzimuthDeg = 135.0;   ///< Azimuth of the sun, degrees (0 = +x, 90 = +y). Default 135.
  double sunElevationDeg = 40.0;  ///< Elevation of the sun, degrees (5 .. 90). Default 40.
  double ambient = 0.35;          ///< Share of light that does not depend on the sun (0 .. 1).
  double skyHorizon = 200.0;      ///< Grey level of the sky at the horizon (0 .. 255).
  double skyZenith = 160.0;       ///< Grey level of the sky 30 degrees above the horizon.

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
  /// Unit vector toward the sun.
  [[nodiscard]] Eigen::Vector3d sunDirection() const;
};

/// A surface material: texture, scale and brightness.
struct Material {
  TextureSpec texture;       ///< Pixels.
  double texelSize = 0.004;  ///< Metres per texel (> 0).
  double albedo = 1.0;       ///< Brightness factor (0 .. 3).

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Everything a World is built from.
struct WorldSpec {
  TerrainOptions terrain;  ///< Extent, shape, rocks.
  /// Ground material (world x, y mapped onto the texture). Default: procedural fbm, 4 mm texels,
  /// high-pass 32 texels (the low frequencies come from albedoVariation instead).
  Material ground;
  /// Slow brightness variation of the ground, so the tiled texture does not repeat visibly:
  /// albedo * (1 + albedoVariation * noise(x / albedoWavelength)). Default 0.3, 4 m.
  double albedoVariation = 0.3;
  double albedoWavelength = 4.0;
  /// Rock material (rocks are mapped from above). Default: procedural cells, 2 mm texels.
  Material rock;
  std::vector<FeatureSpec> features;  ///< Targets and distractors.
  SceneLight light;                   ///< Sun and sky.

  WorldSpec();
  /// \throws vsr::InvalidArgument naming the field (features: also duplicate names).
  void validate() const;
};

/// The built world.
class World {
 public:
  /// Builds terrain, rocks, features and textures (texture files found through \p path).
  /// \throws vsr::InvalidArgument for an invalid spec; vsr::IoError for a missing texture file.
  World(const WorldSpec& spec, const DataPath& path, std::uint64_t seed);

  [[nodiscard]] const WorldSpec& spec() const { return spec_; }
  [[nodiscard]] const Terrain& terrain() const { return terrain_; }
  [[nodiscard]] const std::vector<Feature>& features() const { return features_; }
  /// Index of the feature named \p name, or -1.
  [[nodiscard]] int featureIndex(std::string_view name) const;
  /// Shows or hides feature \p index (all are shown after construction).
  void setFeatureVisible(int index, bool visible);
  [[nodiscard]] bool featureVisible(int index) const;

  [[nodiscard]] const std::vector<MipTexture>& textures() const { return textures_; }
  /// Texture index of the ground and of the rocks.
  [[nodiscard]] int groundTexture() const { return groundTexture_; }
  [[nodiscard]] int rockTexture() const { return rockTexture_; }
  /// Texels per metre of the ground texture.
  [[nodiscard]] double groundTexelsPerMetre() const { return 1.0 / spec_.ground.texelSize; }
  /// Shade of ground grid vertex (i, j): albedo, variation and sun (indices clamped).
  [[nodiscard]] float groundShade(int i, int j) const;
  /// Rock meshes: detailed and coarse version of each rock (same order as terrain().rocks()).
  [[nodiscard]] const std::vector<Mesh>& rockMeshes() const { return rockMeshes_; }
  [[nodiscard]] const std::vector<Mesh>& rockMeshesCoarse() const { return rockMeshesCoarse_; }

 private:
  int addTexture(const TextureSpec& spec, const DataPath& path);

  WorldSpec spec_;
  Terrain terrain_;
  std::vector<TextureSpec> textureSpecs_;
  std::vector<MipTexture> textures_;
  int groundTexture_ = 0;
  int rockTexture_ = 0;
  std::vector<float> groundShade_;
  std::vector<Feature> features_;
  std::vector<bool> visible_;
  std::vector<Mesh> rockMeshes_;
  std::vector<Mesh> rockMeshesCoarse_;
};

}  // namespace vsr::sim
