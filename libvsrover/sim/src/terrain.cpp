// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "random.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"

namespace vsr::sim {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument(message);
}

// Integral of a ramp whose slope goes linearly from 0 to 1 over [-b/2, b/2]: C1 corner.
double softRamp(double u, double b) {
  if (b <= 0.0) return std::max(0.0, u);
  if (u <= -b / 2) return 0.0;
  if (u >= b / 2) return u;
  const double v = u + b / 2;
  return v * v / (2.0 * b);
}

}  // namespace

void TerrainComponent::validate() const {
  if (type == Type::kRolling) {
    require(amplitude >= 0.0 && amplitude <= 20.0,
            "rolling amplitude " + formatNumber(amplitude) + " m must be in [0, 20]");
    require(wavelength > 0.0, "rolling wavelength " + formatNumber(wavelength) + " m must be > 0");
  } else {
    require(std::abs(angleDeg) <= 45.0,
            "ramp angle_deg " + formatNumber(angleDeg) + " must be in [-45, 45]");
    require(length > 0.0, "ramp length " + formatNumber(length) + " m must be > 0");
    require(blend >= 0.0 && blend <= length,
            "ramp blend " + formatNumber(blend) +
                " m must be in [0, length=" + formatNumber(length) + "]");
    require(std::isfinite(start) && std::isfinite(directionDeg),
            "ramp start/direction must be finite");
  }
}

void RandomRocks::validate() const {
  require(density >= 0.0 && density <= 5.0,
          "rock density " + formatNumber(density) + " /m^2 must be in [0, 5]");
  require(minHeight > 0.0 && minHeight <= maxHeight, "rock heights [" + formatNumber(minHeight) +
                                                         ", " + formatNumber(maxHeight) +
                                                         "] must satisfy 0 < min <= max");
  require(minRadius > 0.0 && minRadius <= maxRadius, "rock radii [" + formatNumber(minRadius) +
                                                         ", " + formatNumber(maxRadius) +
                                                         "] must satisfy 0 < min <= max");
  for (const ClearDisc& d : keepClear) {
    require(d.radius >= 0.0, "keep_clear radius " + formatNumber(d.radius) + " must be >= 0");
  }
}

void TerrainOptions::validate() const {
  require(sizeX > 0.0 && sizeY > 0.0, "terrain size [" + formatNumber(sizeX) + ", " +
                                          formatNumber(sizeY) + "] m must be positive");
  require(spacing >= 0.05 && spacing <= 2.0,
          "terrain spacing " + formatNumber(spacing) + " m must be in [0.05, 2]");
  const double vertices = (sizeX / spacing + 1) * (sizeY / spacing + 1);
  require(vertices <= 4.0e6, "terrain grid of " + formatNumber(sizeX) + " x " +
                                 formatNumber(sizeY) + " m at " + formatNumber(spacing) +
                                 " m spacing has " + formatNumber(vertices) +
                                 " vertices (at most 4 million)");
  for (const TerrainComponent& c : components) c.validate();
  for (const Rock& r : rocks) {
    require(r.height > 0.0 && r.radius > 0.0, "rock at (" + formatNumber(r.x) + ", " +
                                                  formatNumber(r.y) +
                                                  ") must have height and radius > 0");
  }
  randomRocks.validate();
}

Terrain::Terrain(const TerrainOptions& options, std::uint64_t seed) : options_(options) {
  options_.validate();
  nx_ = static_cast<int>(std::ceil(options_.sizeX / options_.spacing - 1e-9)) + 1;
  ny_ = static_cast<int>(std::ceil(options_.sizeY / options_.spacing - 1e-9)) + 1;

  // Rolling terms: six sinusoids each, wavelengths around the dominant one, amplitudes
  // proportional to wavelength, scaled so the sum never exceeds the amplitude.
  constexpr double kRel[6] = {1.0, 0.71, 1.37, 0.53, 0.83, 1.9};
  for (std::size_t c = 0; c < options_.components.size(); ++c) {
    const TerrainComponent& tc = options_.components[c];
    if (tc.type != TerrainComponent::Type::kRolling) continue;
    detail::Rng rng(detail::hashSeed(seed, 1000 + c));
    double sum = 0.0;
    for (double r : kRel) sum += r;
    for (double r : kRel) {
      const double dir = rng.uniform(0.0, 2.0 * std::numbers::pi);
      const double k = 2.0 * std::numbers::pi / (tc.wavelength * r);
      waves_.push_back(Wave{k * std::cos(dir), k * std::sin(dir),
                            rng.uniform(0.0, 2.0 * std::numbers::pi), tc.amplitude * r / sum});
    }
  }

  heights_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  minZ_ = 1e300;
  maxZ_ = -1e300;
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const double z = analyticHeight(gridX(i), gridY(j));
      heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
               static_cast<std::size_t>(i)] = static_cast<float>(z);
      minZ_ = std::min(minZ_, z);
      maxZ_ = std::max(maxZ_, z);
    }
  }

  rocks_ = options_.rocks;
  const RandomRocks& rr = options_.randomRocks;
  if (rr.density > 0.0) {
    detail::Rng rng(detail::hashSeed(seed, 2000));
    const double area = options_.sizeX * options_.sizeY;
    const auto count = static_cast<long>(std::lround(rr.density * area));
    for (long k = 0; k < count; ++k) {
      Rock r;
      r.x = rng.uniform(options_.originX, options_.originX + options_.sizeX);
      r.y = rng.uniform(options_.originY, options_.originY + options_.sizeY);
      // Small rocks are more common than big ones: square the uniform draw.
      const double u = rng.uniform();
      r.radius = rr.minRadius + (rr.maxRadius - rr.minRadius) * u * u;
      r.height = rr.minHeight + (rr.maxHeight - rr.minHeight) * rng.uniform() *
                                    (0.5 + 0.5 * (r.radius - rr.minRadius) /
                                               std::max(1e-9, rr.maxRadius - rr.minRadius));
      r.height = std::clamp(r.height, rr.minHeight, rr.maxHeight);
      bool clear = true;
      for (const ClearDisc& d : rr.keepClear) {
        const double dx = r.x - d.x;
        const double dy = r.y - d.y;
        clear = clear && std::sqrt(dx * dx + dy * dy) > d.radius + r.radius;
      }
      if (clear) rocks_.push_back(r);
    }
  }
  rcx_ = static_cast<int>(std::ceil(options_.sizeX / rockCell_)) + 1;
  rcy_ = static_cast<int>(std::ceil(options_.sizeY / rockCell_)) + 1;
  rockCells_.assign(static_cast<std::size_t>(rcx_) * static_cast<std::size_t>(rcy_), {});
  for (std::size_t k = 0; k < rocks_.size(); ++k) {
    const Rock& r = rocks_[k];
    const int i0 =
        std::max(0, static_cast<int>(std::floor((r.x - r.radius - options_.originX) / rockCell_)));
    const int i1 = std::min(
        rcx_ - 1, static_cast<int>(std::floor((r.x + r.radius - options_.originX) / rockCell_)));
    const int j0 =
        std::max(0, static_cast<int>(std::floor((r.y - r.radius - options_.originY) / rockCell_)));
    const int j1 = std::min(
        rcy_ - 1, static_cast<int>(std::floor((r.y + r.radius - options_.originY) / rockCell_)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        rockCells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(rcx_) +
                   static_cast<std::size_t>(i)]
            .push_back(static_cast<std::uint32_t>(k));
      }
    }
  }
}

double Terrain::analyticHeight(double x, double y) const {
  double z = 0.0;
  for (const Wave& w : waves_) z += w.amplitude * std::sin(w.kx * x + w.ky * y + w.phase);
  for (const TerrainComponent& c : options_.components) {
    if (c.type != TerrainComponent::Type::kRamp) continue;
    const double d = c.directionDeg * kRadPerDeg;
    const double u = x * std::cos(d) + y * std::sin(d);
    const double rise = softRamp(u - c.start, c.blend) - softRamp(u - c.start - c.length, c.blend);
    z += std::tan(c.angleDeg * kRadPerDeg) * rise;
  }
  return z;
}

float Terrain::gridHeight(int i, int j) const {
  i = std::clamp(i, 0, nx_ - 1);
  j = std::clamp(j, 0, ny_ - 1);
  return heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                  static_cast<std::size_t>(i)];
}

bool Terrain::contains(double x, double y) const {
  return x >= options_.originX && y >= options_.originY && x <= gridX(nx_ - 1) &&
         y <= gridY(ny_ - 1);
}

double Terrain::baseHeight(double x, double y) const {
  const double fx = std::clamp((x - options_.originX) / options_.spacing, 0.0, nx_ - 1.0);
  const double fy = std::clamp((y - options_.originY) / options_.spacing, 0.0, ny_ - 1.0);
  const int i = std::min(static_cast<int>(fx), nx_ - 2);
  const int j = std::min(static_cast<int>(fy), ny_ - 2);
  const double ax = fx - i;
  const double ay = fy - j;
  const double a = gridHeight(i, j);
  const double b = gridHeight(i + 1, j);
  const double c = gridHeight(i, j + 1);
  const double d = gridHeight(i + 1, j + 1);
  return (a + ax * (b - a)) + ay * ((c + ax * (d - c)) - (a + ax * (b - a)));
}

double Terrain::rockHeight(double x, double y) const {
  const int i = static_cast<int>(std::floor((x - options_.originX) / rockCell_));
  const int j = static_cast<int>(std::floor((y - options_.originY) / rockCell_));
  if (i < 0 || j < 0 || i >= rcx_ || j >= rcy_) return 0.0;
  double h = 0.0;
  for (std::uint32_t k : rockCells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(rcx_) +
                                    static_cast<std::size_t>(i)]) {
    const Rock& r = rocks_[k];
    const double dx = x - r.x;
    const double dy = y - r.y;
    const double q = (dx * dx + dy * dy) / (r.radius * r.radius);
    if (q < 1.0) h = std::max(h, r.height * (1.0 - q));
  }
  return h;
}

Eigen::Vector3d Terrain::baseNormal(double x, double y) const {
  const double e = options_.spacing * 0.5;
  const double dzdx = (baseHeight(x + e, y) - baseHeight(x - e, y)) / (2 * e);
  const double dzdy = (baseHeight(x, y + e) - baseHeight(x, y - e)) / (2 * e);
  return Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();
}

}  // namespace vsr::sim
