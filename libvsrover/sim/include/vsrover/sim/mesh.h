// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Textured triangle meshes in world coordinates, as the renderer draws them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace vsr::sim {

/// A mesh vertex: world position, texture coordinates (level-0 texels of the mesh's texture)
/// and shade (the brightness factor from the sun, the surface's albedo and ambient light).
struct MeshVertex {
  float x = 0.0F;      ///< World x (m).
  float y = 0.0F;      ///< World y (m).
  float z = 0.0F;      ///< World z (m).
  float s = 0.0F;      ///< Texture column coordinate (texels).
  float t = 0.0F;      ///< Texture row coordinate (texels).
  float shade = 1.0F;  ///< Multiplies the texture value (>= 0).
};

/// A textured triangle mesh.
struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t>
      indices;            ///< Three per triangle, counter-clockwise seen from the front.
  int texture = 0;        ///< Index into World::textures().
  bool twoSided = false;  ///< Draw back faces too (thin surfaces).
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< Bounding sphere centre (world).
  float radius = 0.0F;                               ///< Bounding sphere radius (m).

  [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
  /// Recomputes the bounding sphere from the vertices.
  void computeBounds();
  /// Sets each vertex's shade to albedo * (ambient + (1 - ambient) * max(0, n . sun)) with n
  /// the area-weighted vertex normal (|n . sun| for two-sided meshes). \p sun is a unit vector
  /// toward the sun.
  void computeShade(const Eigen::Vector3d& sun, double ambient, double albedo);
  /// Appends a grid of (nu + 1) x (nv + 1) vertices p(u, v), u, v in [0, 1], with texture
  /// coordinates st(u, v), as 2 * nu * nv triangles facing along dp/du x dp/dv.
  template <class P, class ST>
  void addGrid(int nu, int nv, P&& p, ST&& st) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i <= nu; ++i) {
        const double u = static_cast<double>(i) / nu;
        const double v = static_cast<double>(j) / nv;
        const Eigen::Vector3d q = p(u, v);
        const Eigen::Vector2d c = st(u, v);
        vertices.push_back(MeshVertex{static_cast<float>(q.x()), static_cast<float>(q.y()),
                                      static_cast<float>(q.z()), static_cast<float>(c.x()),
                                      static_cast<float>(c.y()), 1.0F});
      }
    }
    const auto row = static_cast<std::uint32_t>(nu + 1);
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const std::uint32_t a =
            base + static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
        indices.insert(indices.end(), {a, a + 1, a + row + 1, a, a + row + 1, a + row});
      }
    }
  }
};

}  // namespace vsr::sim
