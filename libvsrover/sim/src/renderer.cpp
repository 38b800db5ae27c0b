// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/renderer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "random.h"
#include "raster.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::sim {
namespace {

constexpr int kChunkCells = 16;  // base grid cells per chunk side
constexpr int kChunkLevels = 5;  // 16, 8, 4, 2, 1 cells per side
constexpr int kPadding = 64;     // elements after each buffer for vector loads and stores

// Row-major index, computed in size_t.
std::size_t at(int row, int width, int col) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(col);
}

}  // namespace

// A vertex in the camera frame with its screen position (when in front of the near plane).
// Outside the anonymous namespace: Renderer::Impl holds a vector of them.
struct ProjVertex {
  float x, y, z;  // camera frame
  float X, Y, w;  // screen column, row, 1 / z (valid when z > near)
  float s, t, h;  // texture coordinates, shade
};

const char* rasterKernelName(RasterKernel kernel) {
  switch (kernel) {
    case RasterKernel::kAuto: return "auto";
    case RasterKernel::kScalar: return "scalar";
    case RasterKernel::kAvx2: return "avx2";
    case RasterKernel::kAvx512: return "avx512";
  }
  return "?";
}

bool rasterKernelAvailable(RasterKernel kernel) {
  switch (kernel) {
    case RasterKernel::kAuto:
    case RasterKernel::kScalar: return true;
    case RasterKernel::kAvx2:
      return detail::rasterFunction(2) != nullptr && detail::rasterCpuSupports(2);
    case RasterKernel::kAvx512:
      return detail::rasterFunction(3) != nullptr && detail::rasterCpuSupports(3);
  }
  return false;
}

void RenderOptions::validate() const {
  if (!(trilinearBand >= 0.0 && trilinearBand <= 1.0)) {
    throw InvalidArgument("render trilinear_band " + formatNumber(trilinearBand) +
                          " must be in [0, 1]");
  }
  if (!(lodBias >= -2.0 && lodBias <= 4.0)) {
    throw InvalidArgument("render lod_bias " + formatNumber(lodBias) + " must be in [-2, 4]");
  }
  if (!(maxAnisotropy >= 1.0 && maxAnisotropy <= 16.0)) {
    throw InvalidArgument("render max_anisotropy " + formatNumber(maxAnisotropy) +
                          " must be in [1, 16]");
  }
  if (!(nearClip >= 0.001 && nearClip <= 1.0)) {
    throw InvalidArgument("render near_clip " + formatNumber(nearClip) +
                          " m must be in [0.001, 1]");
  }
  if (!(terrainCellRatio >= 0.01 && terrainCellRatio <= 1.0)) {
    throw InvalidArgument("render terrain_cell_ratio " + formatNumber(terrainCellRatio) +
                          " must be in [0.01, 1]");
  }
  if (!(terrainErrorPixels >= 0.1 && terrainErrorPixels <= 20.0)) {
    throw InvalidArgument("render terrain_error_px " + formatNumber(terrainErrorPixels) +
                          " must be in [0.1, 20]");
  }
  if (!(rockMinPixels >= 0.0 && rockMinPixels <= 10.0)) {
    throw InvalidArgument("render rock_min_px " + formatNumber(rockMinPixels) +
                          " must be in [0, 10]");
  }
  if (!rasterKernelAvailable(kernel)) {
    throw InvalidArgument(std::string("render kernel '") + rasterKernelName(kernel) +
                          "' is not available on this CPU or build");
  }
}

void RenderTarget::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (width <= 0 || height <= 0) {
    throw InvalidArgument("render target size " + toString(Size{width, height}) +
                          " must be positive");
  }
  width_ = width;
  height_ = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  color_.assign(n + kPadding, 0);
  depth_.assign(n + kPadding, 0.0F);
}

double RenderTarget::depth(int x, int y) const {
  const float w = inverseDepth(x, y);
  return w > 0.0F ? 1.0 / static_cast<double>(w) : std::numeric_limits<double>::infinity();
}

struct Renderer::Impl {
  struct Chunk {
    int i0 = 0;  // first grid column / row of the chunk
    int j0 = 0;
    float zmin = 0.0F;
    float zmax = 0.0F;
    float error[kChunkLevels] = {};  // height error of each level (m)
  };

  const World* world = nullptr;
  RenderOptions options;
  RasterKernel kernel = RasterKernel::kScalar;
  detail::RasterFn raster = nullptr;
  detail::SkyRowFn sky = nullptr;
  RenderStats stats;

  int ncx = 0;
  int ncy = 0;
  std::vector<Chunk> chunks;
  std::vector<int> levels;                   // per chunk, this frame
  std::vector<std::pair<float, int>> order;  // (distance, chunk) of chunks in view
  std::vector<ProjVertex> verts;             // scratch
  std::vector<detail::TexInfo> texInfo;      // per world texture

  // Per frame.
  Eigen::Matrix3f R;
  Eigen::Vector3f T;
  Eigen::Vector3d centre;  // camera centre in the world
  float px = 0, py = 0, u0 = 0, v0 = 0;
  float nearZ = 0.05F;
  float xl = 0, xr = 0, yt = 0, yb = 0;  // frustum slopes: x / z in [xl, xr], y / z in [yt, yb]
  detail::Frame frame;

  void buildChunks();
  void clearSky(const vpHomogeneousMatrix& cMw, const CameraIntrinsics& cam);
  [[nodiscard]] Eigen::Vector3f toCamera(float x, float y, float z) const {
    return R * Eigen::Vector3f(x, y, z) + T;
  }
  [[nodiscard]] bool sphereVisible(const Eigen::Vector3f& c, float r) const;
  [[nodiscard]] bool boxVisible(float x0, float y0, float z0, float x1, float y1, float z1) const;
  void project(ProjVertex& v) const {
    if (v.z > nearZ) {
      v.w = 1.0F / v.z;
      v.X = u0 + px * v.x * v.w;
      v.Y = v0 + py * v.y * v.w;
    }
  }
  void drawMesh(const Mesh& mesh);
  void drawTerrain();
  void submit(const ProjVertex& a, const ProjVertex& b, const ProjVertex& c, const MipTexture& tex,
              bool twoSided);
  void setup(const ProjVertex& a, const ProjVertex& b, const ProjVertex& c, const MipTexture& tex);
};

void Renderer::Impl::buildChunks() {
  const Terrain& ter = world->terrain();
  const int cellsX = ter.columns() - 1;
  const int cellsY = ter.rows() - 1;
  ncx = std::max(1, (cellsX + kChunkCells - 1) / kChunkCells);
  ncy = std::max(1, (cellsY + kChunkCells - 1) / kChunkCells);
  chunks.resize(static_cast<std::size_t>(ncx) * static_cast<std::size_t>(ncy));
  for (int cj = 0; cj < ncy; ++cj) {
    for (int ci = 0; ci < ncx; ++ci) {
      Chunk& ch = chunks[at(cj, ncx, ci)];
      ch.i0 = ci * kChunkCells;
      ch.j0 = cj * kChunkCells;
      ch.zmin = std::numeric_limits<float>::max();
      ch.zmax = std::numeric_limits<float>::lowest();
      for (int b = 0; b <= kChunkCells; ++b) {
        for (int a = 0; a <= kChunkCells; ++a) {
          const float z = ter.gridHeight(ch.i0 + a, ch.j0 + b);
          ch.zmin = std::min(ch.zmin, z);
          ch.zmax = std::max(ch.zmax, z);
        }
      }
      for (int L = 0; L < kChunkLevels; ++L) {
        const int step = 1 << L;
        float err = 0.0F;
        for (int b = 0; b <= kChunkCells; ++b) {
          for (int a = 0; a <= kChunkCells; ++a) {
            const int a0 = (a / step) * step;
            const int b0 = (b / step) * step;
            const int a1 = std::min(a0 + step, kChunkCells);
            const int b1 = std::min(b0 + step, kChunkCells);
            const float fa =
                a1 > a0 ? static_cast<float>(a - a0) / static_cast<float>(a1 - a0) : 0.0F;
            const float fb =
                b1 > b0 ? static_cast<float>(b - b0) / static_cast<float>(b1 - b0) : 0.0F;
            const auto g = [&](int aa, int bb) { return ter.gridHeight(ch.i0 + aa, ch.j0 + bb); };
            const float top = g(a0, b0) + fa * (g(a1, b0) - g(a0, b0));
            const float bot = g(a0, b1) + fa * (g(a1, b1) - g(a0, b1));
            err = std::max(err, std::abs(g(a, b) - (top + fb * (bot - top))));
          }
        }
        ch.error[L] = err;
      }
    }
  }
  levels.assign(chunks.size(), 0);
}

bool Renderer::Impl::sphereVisible(const Eigen::Vector3f& c, float r) const {
  if (c.z() < nearZ - r) return false;
  // Distances to the four side planes (normals pointing inside).
  const auto inside = [&](float nx, float nz) {
    const float len = std::sqrt(nx * nx + nz * nz);
    return (nx * c.x() + nz * c.z()) / len >= -r;
  };
  const auto insideY = [&](float ny, float nz) {
    const float len = std::sqrt(ny * ny + nz * nz);
    return (ny * c.y() + nz * c.z()) / len >= -r;
  };
  return inside(1.0F, -xl) && inside(-1.0F, xr) && insideY(1.0F, -yt) && insideY(-1.0F, yb);
}

bool Renderer::Impl::boxVisible(float x0, float y0, float z0, float x1, float y1, float z1) const {
  int outNear = 0;
  int outL = 0;
  int outR = 0;
  int outT = 0;
  int outB = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f p = toCamera((k & 1) ? x1 : x0, (k & 2) ? y1 : y0, (k & 4) ? z1 : z0);
    outNear += p.z() < nearZ ? 1 : 0;
    outL += p.x() < xl * p.z() ? 1 : 0;
    outR += p.x() > xr * p.z() ? 1 : 0;
    outT += p.y() < yt * p.z() ? 1 : 0;
    outB += p.y() > yb * p.z() ? 1 : 0;
  }
  return outNear < 8 && outL < 8 && outR < 8 && outT < 8 && outB < 8;
}

void Renderer::Impl::clearSky(const vpHomogeneousMatrix& cMw, const CameraIntrinsics& cam) {
  const SceneLight& light = world->spec().light;
  // World "up" in the camera frame: third row of the rotation cRw.
  const Eigen::Vector3d up(cMw[0][2], cMw[1][2], cMw[2][2]);
  const auto elev = [&](double c, double r) {
    const Eigen::Vector3d ray = cam.ray(Point2d{c, r});
    return ray.dot(up) / ray.norm();  // sin(elevation)
  };
  const double W = cam.width - 1.0;
  const double H = cam.height - 1.0;
  const double e00 = elev(0, 0);
  const double ec = (elev(W, 0) - e00) / std::max(1.0, W);
  const double er = (elev(0, H) - e00) / std::max(1.0, H);
  const double kScale = 1.0 / 0.5;  // full zenith shade 30 degrees above the horizon
  const auto horizon = static_cast<float>(light.skyHorizon);
  const auto zenith = static_cast<float>(light.skyZenith);
  const auto de = static_cast<float>(ec * kScale);
  for (int r = 0; r < cam.height; ++r) {
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(r) * cam.width;
    sky(frame.color + offset, frame.depth + offset, cam.width,
        static_cast<float>((e00 + er * r) * kScale), de, horizon, zenith);
  }
}

void Renderer::Impl::setup(const ProjVertex& a, const ProjVertex& b, const ProjVertex& c,
                           const MipTexture& tex) {
  const float W = static_cast<float>(frame.width);
  const float H = static_cast<float>(frame.height);
  const float minX = std::min({a.X, b.X, c.X});
  const float maxX = std::max({a.X, b.X, c.X});
  const float minY = std::min({a.Y, b.Y, c.Y});
  const float maxY = std::max({a.Y, b.Y, c.Y});
  if (maxX <= 0.0F || minX >= W || maxY <= 0.0F || minY >= H) return;
  const double X0 = a.X;
  const double Y0 = a.Y;
  const double dX1 = static_cast<double>(b.X) - X0;
  const double dY1 = static_cast<double>(b.Y) - Y0;
  const double dX2 = static_cast<double>(c.X) - X0;
  const double dY2 = static_cast<double>(c.Y) - Y0;
  const double area = dX1 * dY2 - dX2 * dY1;
  if (std::abs(area) < 1e-7) return;
  const double inv = 1.0 / area;

  // Texture coordinates relative to a whole number of texture periods near vertex a.
  const double w0 = tex.width(0);
  const double h0 = tex.height(0);
  const double sOff = w0 * std::floor(a.s / w0);
  const double tOff = h0 * std::floor(a.t / h0);

  detail::Triangle tri;
  tri.x[0] = a.X;
  tri.x[1] = b.X;
  tri.x[2] = c.X;
  tri.y[0] = a.Y;
  tri.y[1] = b.Y;
  tri.y[2] = c.Y;
  const auto plane = [&](double A0, double A1, double A2) {
    const double dx = ((A1 - A0) * dY2 - (A2 - A0) * dY1) * inv;
    const double dy = ((A2 - A0) * dX1 - (A1 - A0) * dX2) * inv;
    return detail::Plane{static_cast<float>(A0 - dx * X0 - dy * Y0), static_cast<float>(dx),
                         static_cast<float>(dy)};
  };
  const double wa = a.w;
  const double wb = b.w;
  const double wc = c.w;
  tri.w = plane(wa, wb, wc);
  tri.s = plane((a.s - sOff) * wa, (b.s - sOff) * wb, (c.s - sOff) * wc);
  tri.t = plane((a.t - tOff) * wa, (b.t - tOff) * wb, (c.t - tOff) * wc);
  tri.h = plane(a.h * wa, b.h * wb, c.h * wc);

  tri.tex = &texInfo[static_cast<std::size_t>(&tex - world->textures().data())];
  // Mip level at each vertex from the exact screen derivatives of s = (s/Z) Z and t there:
  // ds/dx = (d(s/Z)/dx - s d(1/Z)/dx) Z, likewise; the footprint is the longer derivative vector
  // shortened by up to the anisotropy limit, but not below the shorter one. The level is then
  // interpolated linearly over the triangle.
  if (options.filter != RenderOptions::Filter::kNearest) {
    const double inv2 = 1.0 / (options.maxAnisotropy * options.maxAnisotropy);
    const auto lodAt = [&](double X, double Y) {
      double w = tri.w.c0 + static_cast<double>(tri.w.dx) * X + static_cast<double>(tri.w.dy) * Y;
      if (!(w > 0.0)) w = std::max({wa, wb, wc});
      const double z = 1.0 / w;
      const double s =
          (tri.s.c0 + static_cast<double>(tri.s.dx) * X + static_cast<double>(tri.s.dy) * Y) * z;
      const double t =
          (tri.t.c0 + static_cast<double>(tri.t.dx) * X + static_cast<double>(tri.t.dy) * Y) * z;
      const double dsx = (tri.s.dx - s * tri.w.dx) * z;
      const double dtx = (tri.t.dx - t * tri.w.dx) * z;
      const double dsy = (tri.s.dy - s * tri.w.dy) * z;
      const double dty = (tri.t.dy - t * tri.w.dy) * z;
      const double a2 = dsx * dsx + dtx * dtx;
      const double b2 = dsy * dsy + dty * dty;
      const double r2 = std::max(std::min(a2, b2), std::max(a2, b2) * inv2);
      return r2 > 1e-30 ? 0.5 * std::log2(r2) + options.lodBias : -50.0;
    };
    tri.lod = plane(lodAt(a.X, a.Y), lodAt(b.X, b.Y), lodAt(c.X, c.Y));
  }
  const double band = options.trilinearBand;
  tri.bandC0 = static_cast<float>((1.0 - band) / 2);
  tri.bandK = band > 0.0 ? static_cast<float>(1.0 / band) : 1e30F;
  switch (options.filter) {
    case RenderOptions::Filter::kTrilinear: tri.mode = detail::Mode::kTrilinear; break;
    case RenderOptions::Filter::kBilinear: tri.mode = detail::Mode::kBilinear; break;
    case RenderOptions::Filter::kNearest: tri.mode = detail::Mode::kNearest; break;
  }
  stats.pixelsCovered += raster(tri, frame);
  ++stats.trianglesDrawn;
}

void Renderer::Impl::submit(const ProjVertex& a, const ProjVertex& b, const ProjVertex& c,
                            const MipTexture& tex, bool twoSided) {
  ++stats.trianglesSubmitted;
  if (!twoSided) {
    // Front faces have their normal toward the camera (at the origin).
    const float e1x = b.x - a.x, e1y = b.y - a.y, e1z = b.z - a.z;
    const float e2x = c.x - a.x, e2y = c.y - a.y, e2z = c.z - a.z;
    const float nx = e1y * e2z - e1z * e2y;
    const float ny = e1z * e2x - e1x * e2z;
    const float nz = e1x * e2y - e1y * e2x;
    if (nx * a.x + ny * a.y + nz * a.z >= 0.0F) return;
  }
  const bool ina = a.z > nearZ;
  const bool inb = b.z > nearZ;
  const bool inc = c.z > nearZ;
  if (ina && inb && inc) {
    setup(a, b, c, tex);
    return;
  }
  if (!ina && !inb && !inc) return;
  // Clip against the near plane (Sutherland-Hodgman); at most four vertices come out.
  const ProjVertex in[3] = {a, b, c};
  ProjVertex out[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const ProjVertex& p = in[k];
    const ProjVertex& q = in[(k + 1) % 3];
    const bool pin = p.z > nearZ;
    const bool qin = q.z > nearZ;
    if (pin) out[n++] = p;
    if (pin != qin) {
      const float f = (nearZ - p.z) / (q.z - p.z);
      ProjVertex v{};
      v.x = p.x + f * (q.x - p.x);
      v.y = p.y + f * (q.y - p.y);
      v.z = nearZ * 1.0001F;
      v.s = p.s + f * (q.s - p.s);
      v.t = p.t + f * (q.t - p.t);
      v.h = p.h + f * (q.h - p.h);
      project(v);
      out[n++] = v;
    }
  }
  for (int k = 1; k + 1 < n; ++k) setup(out[0], out[k], out[k + 1], tex);
}

void Renderer::Impl::drawMesh(const Mesh& mesh) {
  const Eigen::Vector3f c = toCamera(mesh.centre.x(), mesh.centre.y(), mesh.centre.z());
  if (!sphereVisible(c, mesh.radius)) return;
  verts.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const MeshVertex& m = mesh.vertices[i];
    const Eigen::Vector3f p = toCamera(m.x, m.y, m.z);
    ProjVertex& v = verts[i];
    v.x = p.x();
    v.y = p.y();
    v.z = p.z();
    v.s = m.s;
    v.t = m.t;
    v.h = m.shade;
    project(v);
  }
  const MipTexture& tex = world->textures()[static_cast<std::size_t>(mesh.texture)];
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    submit(verts[mesh.indices[k]], verts[mesh.indices[k + 1]], verts[mesh.indices[k + 2]], tex,
           mesh.twoSided);
  }
}

void Renderer::Impl::drawTerrain() {
  const Terrain& ter = world->terrain();
  const float sp = static_cast<float>(ter.spacing());
  const float ox = static_cast<float>(ter.options().originX);
  const float oy = static_cast<float>(ter.options().originY);
  const float f = std::max(px, py);
  const float tpm = static_cast<float>(world->groundTexelsPerMetre());
  const float ratio = static_cast<float>(options.terrainCellRatio);
  const float tau = static_cast<float>(options.terrainErrorPixels);

  order.clear();
  for (int cj = 0; cj < ncy; ++cj) {
    for (int ci = 0; ci < ncx; ++ci) {
      const std::size_t idx = at(cj, ncx, ci);
      const Chunk& ch = chunks[idx];
      const float x0 = ox + static_cast<float>(ch.i0) * sp;
      const float y0 = oy + static_cast<float>(ch.j0) * sp;
      const float x1 = x0 + kChunkCells * sp;
      const float y1 = y0 + kChunkCells * sp;
      // Distance from the camera to the chunk's box.
      const double dx = std::max({static_cast<double>(x0) - centre.x(), 0.0, centre.x() - x1});
      const double dy = std::max({static_cast<double>(y0) - centre.y(), 0.0, centre.y() - y1});
      const double dz =
          std::max({static_cast<double>(ch.zmin) - centre.z(), 0.0, centre.z() - ch.zmax});
      const float d = static_cast<float>(std::max(0.1, std::sqrt(dx * dx + dy * dy + dz * dz)));
      int lvl = 0;
      for (int L = kChunkLevels - 1; L > 0; --L) {
        const float cell = sp * static_cast<float>(1 << L);
        if (cell <= ratio * d && ch.error[L] * f / d <= tau) {
          lvl = L;
          break;
        }
      }
      levels[idx] = lvl;
      if (boxVisible(x0, y0, ch.zmin, x1, y1, ch.zmax))
        order.emplace_back(d, static_cast<int>(idx));
    }
  }
  std::sort(order.begin(), order.end());
  stats.chunksDrawn = static_cast<int>(order.size());
  const MipTexture& tex = world->textures()[static_cast<std::size_t>(world->groundTexture())];

  for (const auto& [dist, idx] : order) {
    const Chunk& ch = chunks[static_cast<std::size_t>(idx)];
    const int ci = idx % ncx;
    const int cj = idx / ncx;
    const int L = levels[static_cast<std::size_t>(idx)];
    const int step = 1 << L;
    const int n = kChunkCells >> L;
    const auto neighbour = [&](int di, int dj) {
      const int i = ci + di;
      const int j = cj + dj;
      if (i < 0 || j < 0 || i >= ncx || j >= ncy) return L;
      return std::max(L, levels[at(j, ncx, i)]);
    };
    const int nl[4] = {neighbour(-1, 0), neighbour(1, 0), neighbour(0, -1), neighbour(0, 1)};
    verts.resize(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 1));
    for (int b = 0; b <= n; ++b) {
      for (int a = 0; a <= n; ++a) {
        const int gi = ch.i0 + a * step;
        const int gj = ch.j0 + b * step;
        float z = ter.gridHeight(gi, gj);
        // Stitch an edge to a coarser neighbour: put the vertex on the neighbour's edge.
        const auto stitch = [&](int along, int coarse, bool alongX, int fixed) {
          const int m = 1 << (coarse - L);
          const int rem = along % m;
          if (rem == 0) return;
          const int lo = (along - rem) * step;
          const int hi = lo + m * step;
          const float za =
              alongX ? ter.gridHeight(ch.i0 + lo, fixed) : ter.gridHeight(fixed, ch.j0 + lo);
          const float zb =
              alongX ? ter.gridHeight(ch.i0 + hi, fixed) : ter.gridHeight(fixed, ch.j0 + hi);
          z = za + (zb - za) * (static_cast<float>(rem) / static_cast<float>(m));
        };
        if (a == 0 && nl[0] > L) stitch(b, nl[0], false, gi);
        if (a == n && nl[1] > L) stitch(b, nl[1], false, gi);
        if (b == 0 && nl[2] > L) stitch(a, nl[2], true, gj);
        if (b == n && nl[3] > L) stitch(a, nl[3], true, gj);
        const float x = ox + static_cast<float>(gi) * sp;
        const float y = oy + static_cast<float>(gj) * sp;
        const Eigen::Vector3f p = toCamera(x, y, z);
        ProjVertex& v = verts[at(b, n + 1, a)];
        v.x = p.x();
        v.y = p.y();
        v.z = p.z();
        v.s = x * tpm;
        v.t = y * tpm;
        v.h = world->groundShade(gi, gj);
        project(v);
      }
    }
    const std::size_t row = static_cast<std::size_t>(n) + 1;
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        const std::size_t i00 = static_cast<std::size_t>(b) * row + static_cast<std::size_t>(a);
        const ProjVertex& v00 = verts[i00];
        const ProjVertex& v10 = verts[i00 + 1];
        const ProjVertex& v01 = verts[i00 + row];
        const ProjVertex& v11 = verts[i00 + row + 1];
        submit(v00, v10, v11, tex, false);
        submit(v00, v11, v01, tex, false);
      }
    }
  }
}

Renderer::Renderer(const World& world, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.validate();
  impl_->world = &world;
  impl_->options = options;
  RasterKernel k = options.kernel;
  if (k == RasterKernel::kAuto) {
    k = rasterKernelAvailable(RasterKernel::kAvx512) ? RasterKernel::kAvx512
        : rasterKernelAvailable(RasterKernel::kAvx2) ? RasterKernel::kAvx2
                                                     : RasterKernel::kScalar;
  }
  impl_->kernel = k;
  const int id = k == RasterKernel::kAvx512 ? 3 : k == RasterKernel::kAvx2 ? 2 : 1;
  impl_->raster = detail::rasterFunction(id);
  impl_->sky = detail::skyRowFunction(std::min(id, 2));
  impl_->buildChunks();
  for (const MipTexture& t : world.textures()) {
    detail::TexInfo info;
    info.texels = t.packedAll();
    for (int l = 0; l < t.levels() && l < 16; ++l) info.offsets[l] = t.levelOffset(l);
    info.log2w = std::countr_zero(static_cast<unsigned>(t.width(0)));
    info.log2h = std::countr_zero(static_cast<unsigned>(t.height(0)));
    info.maxLevel = std::min(t.levels(), 16) - 1;
    impl_->texInfo.push_back(info);
  }
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const RenderOptions& Renderer::options() const {
  return impl_->options;
}
RasterKernel Renderer::kernel() const {
  return impl_->kernel;
}
const RenderStats& Renderer::stats() const {
  return impl_->stats;
}

void Renderer::render(const vpHomogeneousMatrix& cMw, const CameraIntrinsics& camera,
                      RenderTarget& target) {
  Impl& m = *impl_;
  target.resize(camera.width, camera.height);
  m.stats = RenderStats{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      m.R(r, c) = static_cast<float>(cMw[static_cast<unsigned>(r)][static_cast<unsigned>(c)]);
    m.T(r) = static_cast<float>(cMw[static_cast<unsigned>(r)][3]);
  }
  const vpHomogeneousMatrix wMc = cMw.inverse();
  m.centre = Eigen::Vector3d(wMc[0][3], wMc[1][3], wMc[2][3]);
  m.px = static_cast<float>(camera.px);
  m.py = static_cast<float>(camera.py);
  m.u0 = static_cast<float>(camera.u0);
  m.v0 = static_cast<float>(camera.v0);
  m.nearZ = static_cast<float>(m.options.nearClip);
  m.xl = static_cast<float>((-0.5 - camera.u0) / camera.px);
  m.xr = static_cast<float>((camera.width - 0.5 - camera.u0) / camera.px);
  m.yt = static_cast<float>((-0.5 - camera.v0) / camera.py);
  m.yb = static_cast<float>((camera.height - 0.5 - camera.v0) / camera.py);
  m.frame = detail::Frame{target.colorData(), target.depthData(), camera.width, camera.height};
  m.clearSky(cMw, camera);

  const World& w = *m.world;
  for (std::size_t i = 0; i < w.features().size(); ++i) {
    if (w.featureVisible(static_cast<int>(i))) m.drawMesh(w.features()[i].mesh());
  }
  const float f = std::max(m.px, m.py);
  for (std::size_t i = 0; i < w.rockMeshes().size(); ++i) {
    const Mesh& fine = w.rockMeshes()[i];
    const Eigen::Vector3f c = m.toCamera(fine.centre.x(), fine.centre.y(), fine.centre.z());
    if (c.z() <= 0.0F) continue;
    const float rpx = f * fine.radius / c.z();
    if (rpx < static_cast<float>(m.options.rockMinPixels)) continue;
    const long before = m.stats.trianglesDrawn;
    m.drawMesh(rpx < 8.0F ? w.rockMeshesCoarse()[i] : fine);
    if (m.stats.trianglesDrawn > before) ++m.stats.rocksDrawn;
  }
  m.drawTerrain();
}

void exposeImage(GrayView radiance, double gain, double offset, double noiseSigma,
                 std::uint64_t seed, GrayImage& out) {
  if (radiance.empty()) throw InvalidArgument("exposeImage: empty radiance image");
  if (!(gain >= 0.0) || !(noiseSigma >= 0.0) || !std::isfinite(offset)) {
    throw InvalidArgument("exposeImage: gain " + formatNumber(gain) + " and noise sigma " +
                          formatNumber(noiseSigma) + " must be >= 0 and offset " +
                          formatNumber(offset) + " finite");
  }
  out.resize(radiance.width(), radiance.height());
  // Gaussian noise in 1/16 grey levels: each row takes a window of a fixed table at a random
  // offset drawn from the seed (cheap, and no pattern repeats between rows or frames).
  thread_local std::vector<std::int16_t> table;
  thread_local double tableSigma = -1.0;
  constexpr std::size_t kTable = 1U << 16;
  const std::size_t need = kTable + static_cast<std::size_t>(radiance.width());
  if (tableSigma != noiseSigma || table.size() < need) {
    detail::Rng rng(0x5EED0F7AB1EULL);
    table.resize(std::max(need, table.size()));
    for (std::size_t i = 0; i < kTable; ++i) {
      table[i] = static_cast<std::int16_t>(
          std::clamp(std::lround(rng.normal() * noiseSigma * 16.0), -32000L, 32000L));
    }
    for (std::size_t i = kTable; i < table.size(); ++i) table[i] = table[i - kTable];
    tableSigma = noiseSigma;
  }
  static const detail::ExposeFn expose =
      detail::exposeFunction(rasterKernelAvailable(RasterKernel::kAvx2) ? 2 : 1);
  detail::Rng rng(seed);
  for (int y = 0; y < radiance.height(); ++y) {
    const std::size_t start = static_cast<std::size_t>(rng.next() % kTable);
    expose(radiance.row(y), table.data() + start, radiance.width(), static_cast<float>(gain),
           static_cast<float>(offset), out.row(y));
  }
}

}  // namespace vsr::sim
