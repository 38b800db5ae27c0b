// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Target features and distractors: textured 3-D shapes standing on the ground (a rock face, a
/// ledge, a bush, a truck bumper).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vsrover/sim/mesh.h"
#include "vsrover/sim/texture.h"

namespace vsr::sim {

/// What a feature looks like and where it stands.
///
/// Feature frame: origin on the ground at (x, y) raised by z, local x = the direction the front
/// faces (azimuth yaw_deg), local z up, local y to the left seen from behind (to the right of
/// someone looking at the front). Sizes: depth along local x, width along local y, height along
/// local z.
struct FeatureSpec {
  /// Shape of the feature.
  enum class Shape {
    kPatch,  ///< A rectangle in the local y-z plane facing +x (a rock face, a sign).
    kBox,    ///< A box, bottom open (a ledge, a bumper, a truck body).
    kDome,   ///< Half an ellipsoid (a boulder, a bush).
  };
  std::string name;  ///< Unique name (the target refers to it).
  Shape shape = Shape::kPatch;
  double x = 0.0;         ///< World x of the origin (m).
  double y = 0.0;         ///< World y of the origin (m).
  double z = 0.0;         ///< Height of the origin above the ground at (x, y) (m).
  double yawDeg = 180.0;  ///< Azimuth the front faces, degrees (0 = +x). Default 180.
  double tiltDeg = 0.0;   ///< Backward lean of the shape about local y, degrees (-90 .. 90; 90 lays
                          ///< a patch flat, facing up).
  double width = 1.0;     ///< Along local y (m, > 0).
  double height = 1.0;    ///< Along local z (m, > 0).
  double depth = 0.5;     ///< Along local x (m, > 0; unused by patches).
  double relief = 0.0;    ///< Amplitude of smooth bumps on the surface (m, >= 0).
  double reliefScale = 0.3;  ///< Wavelength of the bumps (m, > 0).
  TextureSpec texture;       ///< Surface texture.
  double texelSize = 0.003;  ///< Metres per texel on the surface (> 0).
  double albedo = 1.0;       ///< Brightness factor (0 .. 3).
  bool distractor = false;   ///< Informative: a look-alike of the target.

  /// \throws vsr::InvalidArgument naming the field (and the feature).
  void validate() const;
};

/// Human-readable shape name ("patch", "box", "dome").
const char* shapeName(FeatureSpec::Shape shape);

/// A built feature: its pose in the world and its mesh.
class Feature {
 public:
  /// Builds the mesh of \p spec standing on the ground at height \p groundZ; \p texture is the
  /// index of its texture in the world; \p seed drives the relief.
  Feature(const FeatureSpec& spec, double groundZ, int texture, std::uint64_t seed);

  [[nodiscard]] const FeatureSpec& spec() const { return spec_; }
  [[nodiscard]] const std::string& name() const { return spec_.name; }
  /// Pose of the feature frame in the world (world <- feature).
  [[nodiscard]] const Eigen::Isometry3d& wMf() const { return wMf_; }
  [[nodiscard]] const Mesh& mesh() const { return mesh_; }
  [[nodiscard]] Mesh& mesh() { return mesh_; }

  /// The point of the feature's surface seen from the front at local (y, z): where a ray along
  /// local -x, coming from in front of the feature, first meets the mesh. World coordinates;
  /// std::nullopt when the ray misses.
  [[nodiscard]] std::optional<Eigen::Vector3d> frontSurfacePoint(double localY,
                                                                 double localZ) const;

 private:
  FeatureSpec spec_;
  Eigen::Isometry3d wMf_ = Eigen::Isometry3d::Identity();
  Mesh mesh_;
};

/// First intersection of the ray o + t d (t > 0) with \p mesh (both sides), or std::nullopt.
std::optional<double> intersectRay(const Mesh& mesh, const Eigen::Vector3d& o,
                                   const Eigen::Vector3d& d);

}  // namespace vsr::sim
