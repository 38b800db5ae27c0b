// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The ground: a smooth height field (flat, rolling, slopes) plus rocks.
///
/// World frame: x and y horizontal, z up, metres. The smooth part is sampled on a regular grid
/// (rendered as a mesh, interpolated bilinearly for wheel contacts); rocks are paraboloid caps
/// on top of it, exact for the wheels and drawn as their own meshes.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace vsr::sim {

/// One term of the smooth height field; the terms are added.
struct TerrainComponent {
  enum class Type {
    kRolling,  ///< Sum of sinusoids of random direction and phase: undulating ground.
    kRamp,     ///< A planar slope between two distances along a direction, flat on both sides.
  };
  Type type = Type::kRolling;
  /// Rolling: largest height above or below the mean, metres (>= 0). Default 0.1.
  double amplitude = 0.1;
  /// Rolling: dominant wavelength, metres (> 0). Default 6.
  double wavelength = 6.0;
  /// Ramp: slope angle in degrees (-45 .. 45; positive rises along the direction). Default 10.
  double angleDeg = 10.0;
  /// Ramp: azimuth of the direction in degrees (0 = +x, 90 = +y). Default 0.
  double directionDeg = 0.0;
  /// Ramp: distance along the direction (from the world origin) where the slope starts. Default 0.
  double start = 0.0;
  /// Ramp: horizontal length of the slope, metres (> 0). Default 10.
  double length = 10.0;
  /// Ramp: length of the rounded transitions at both ends, metres (>= 0, <= length). Default 1.
  double blend = 1.0;

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// A rock on the ground: a paraboloid cap z = height * (1 - (r / radius)^2) for r < radius.
struct Rock {
  double x = 0.0;        ///< Centre, world x (m).
  double y = 0.0;        ///< Centre, world y (m).
  double height = 0.08;  ///< Height above the smooth ground (m, > 0).
  double radius = 0.2;   ///< Radius of the base (m, > 0).
};

/// A disc kept free of random rocks.
struct ClearDisc {
  double x = 0.0;       ///< Centre, world x (m).
  double y = 0.0;       ///< Centre, world y (m).
  double radius = 1.0;  ///< Radius (m, >= 0).
};

/// Rocks scattered at random (seeded) over the terrain.
struct RandomRocks {
  double density = 0.0;     ///< Rocks per square metre (0 .. 5). Default 0 (none).
  double minHeight = 0.02;  ///< Height range (m), 0 < min <= max. Default 0.02 .. 0.08.
  double maxHeight = 0.08;
  double minRadius = 0.08;  ///< Base radius range (m), 0 < min <= max. Default 0.08 .. 0.25.
  double maxRadius = 0.25;
  std::vector<ClearDisc> keepClear;  ///< Discs where no random rock is placed.

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Extent, resolution and shape of the terrain.
struct TerrainOptions {
  double originX = -10.0;  ///< World x of the grid's first column (m). Default -10.
  double originY = -20.0;  ///< World y of the grid's first row (m). Default -20.
  double sizeX = 60.0;     ///< Extent along x (m, > 0). Default 60.
  double sizeY = 40.0;     ///< Extent along y (m, > 0). Default 40.
  /// Grid spacing (m, 0.05 .. 2). Default 0.25 (the smooth part has wavelengths of metres).
  double spacing = 0.25;
  std::vector<TerrainComponent> components;  ///< Summed; empty: flat at z = 0.
  std::vector<Rock> rocks;                   ///< Rocks placed by hand (disturbances).
  RandomRocks randomRocks;                   ///< Rocks scattered at random.

  /// \throws vsr::InvalidArgument naming the field (also for a grid over 4 million vertices).
  void validate() const;
};

/// The terrain: smooth grid plus rocks. Immutable once built.
class Terrain {
 public:
  /// Builds the grid and places the rocks (random ones from \p seed).
  /// \throws vsr::InvalidArgument for invalid options.
  Terrain(const TerrainOptions& options, std::uint64_t seed);

  [[nodiscard]] const TerrainOptions& options() const { return options_; }
  /// Grid vertices along x and y.
  [[nodiscard]] int columns() const { return nx_; }
  [[nodiscard]] int rows() const { return ny_; }
  [[nodiscard]] double spacing() const { return options_.spacing; }
  /// World x of grid column \p i, world y of grid row \p j.
  [[nodiscard]] double gridX(int i) const { return options_.originX + i * options_.spacing; }
  [[nodiscard]] double gridY(int j) const { return options_.originY + j * options_.spacing; }
  /// Smooth height at grid vertex (i, j) (indices are clamped to the grid).
  [[nodiscard]] float gridHeight(int i, int j) const;
  /// Lowest and highest grid heights.
  [[nodiscard]] double minHeight() const { return minZ_; }
  [[nodiscard]] double maxHeight() const { return maxZ_; }
  /// Whether (x, y) lies on the grid.
  [[nodiscard]] bool contains(double x, double y) const;

  /// Smooth height at (x, y): bilinear in the grid cell (the edge heights continue outside).
  [[nodiscard]] double baseHeight(double x, double y) const;
  /// Height of the rocks above the smooth ground at (x, y) (0 away from rocks; the highest cap
  /// where rocks overlap).
  [[nodiscard]] double rockHeight(double x, double y) const;
  /// Ground height: baseHeight + rockHeight.
  [[nodiscard]] double height(double x, double y) const {
    return baseHeight(x, y) + rockHeight(x, y);
  }
  /// Unit upward normal of the smooth ground at (x, y).
  [[nodiscard]] Eigen::Vector3d baseNormal(double x, double y) const;
  /// The analytic smooth height (what the grid samples), for tests.
  [[nodiscard]] double analyticHeight(double x, double y) const;

  /// Every rock, placed and random.
  [[nodiscard]] const std::vector<Rock>& rocks() const { return rocks_; }

 private:
  struct Wave {
    double kx, ky, phase, amplitude;
  };
  TerrainOptions options_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<float> heights_;
  std::vector<Wave> waves_;
  std::vector<Rock> rocks_;
  // Rock lookup: rock indices per cell of a coarse grid.
  double rockCell_ = 1.0;
  int rcx_ = 0;
  int rcy_ = 0;
  std::vector<std::vector<std::uint32_t>> rockCells_;
  double minZ_ = 0.0;
  double maxZ_ = 0.0;
};

}  // namespace vsr::sim
