// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/texture.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include "random.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/imageio/image_file.h"

namespace vsr::sim {
namespace {

bool isPow2(int v) {
  return v > 0 && std::has_single_bit(static_cast<unsigned>(v));
}

std::uint8_t clampByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// Tileable value noise lattice value in [-1, 1].
double lattice(std::uint64_t seed, int octave, int i, int j) {
  const std::uint64_t h =
      detail::hashSeed(seed, (static_cast<std::uint64_t>(octave) << 48) ^
                                 (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 24) ^
                                 static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)));
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

double quintic(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// Fractal value noise, tiling with period `size`; the coarsest octave has `scale` texels.
std::vector<double> fbm(int size, double scale, int octaves, std::uint64_t seed) {
  std::vector<double> out(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0.0);
  double amplitude = 1.0;
  double period = scale;
  for (int o = 0; o < octaves; ++o) {
    const int cells = std::max(1, static_cast<int>(std::lround(size / period)));
    const double step = static_cast<double>(cells) / size;
    for (int y = 0; y < size; ++y) {
      const double fy = (y + 0.5) * step;
      const int j0 = static_cast<int>(std::floor(fy));
      const double ty = quintic(fy - j0);
      for (int x = 0; x < size; ++x) {
        const double fx = (x + 0.5) * step;
        const int i0 = static_cast<int>(std::floor(fx));
        const double tx = quintic(fx - i0);
        const int i1 = (i0 + 1) % cells;
        const int j1 = (j0 + 1) % cells;
        const double a = lattice(seed, o, i0 % cells, j0 % cells);
        const double b = lattice(seed, o, i1, j0 % cells);
        const double c = lattice(seed, o, i0 % cells, j1);
        const double d = lattice(seed, o, i1, j1);
        const double v = (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
        out[static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
            static_cast<std::size_t>(x)] += amplitude * v;
      }
    }
    amplitude *= 0.6;
    period /= 2.0;
    if (period < 1.0) break;
  }
  return out;
}

// Cellular noise (distance to the second-nearest minus nearest feature point), tiling: cracks
// between cobbles, plus some fbm inside the cells.
std::vector<double> cells(int size, double scale, int octaves, std::uint64_t seed) {
  const int n = std::max(1, static_cast<int>(std::lround(size / scale)));
  const double cell = static_cast<double>(size) / n;
  std::vector<double> px(static_cast<std::size_t>(n * n));
  std::vector<double> py(px.size());
  detail::Rng rng(detail::hashSeed(seed, 77));
  for (std::size_t k = 0; k < px.size(); ++k) {
    px[k] = rng.uniform();
    py[k] = rng.uniform();
  }
  std::vector<double> detail =
      fbm(size, std::max(2.0, scale / 4.0), std::max(1, octaves - 2), detail::hashSeed(seed, 78));
  std::vector<double> out(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double fx = (x + 0.5) / cell;
      const double fy = (y + 0.5) / cell;
      const int ci = static_cast<int>(std::floor(fx));
      const int cj = static_cast<int>(std::floor(fy));
      double d1 = 1e9;
      double d2 = 1e9;
      double shadeOf1 = 0.0;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int i = ci + di;
          const int j = cj + dj;
          const int wi = ((i % n) + n) % n;
          const int wj = ((j % n) + n) % n;
          const std::size_t k = static_cast<std::size_t>(wj) * static_cast<std::size_t>(n) +
                                static_cast<std::size_t>(wi);
          const double dx = i + px[k] - fx;
          const double dy = j + py[k] - fy;
          const double d = std::sqrt(dx * dx + dy * dy);
          if (d < d1) {
            d2 = d1;
            d1 = d;
            shadeOf1 = lattice(seed, 99, wi, wj);
          } else if (d < d2) {
            d2 = d;
          }
        }
      }
      const double crack = std::min(1.0, (d2 - d1) * 4.0);
      const std::size_t idx = static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                              static_cast<std::size_t>(x);
      out[idx] = 1.2 * crack + 0.5 * shadeOf1 + 0.5 * detail[idx] - 0.6 * d1;
    }
  }
  return out;
}

// Painted, dirty metal: horizontal ribs, bolts on a grid, rust blotches.
std::vector<double> stripes(int size, double scale, int octaves, std::uint64_t seed) {
  std::vector<double> dirt = fbm(size, std::max(2.0, scale), octaves, detail::hashSeed(seed, 5));
  std::vector<double> blotch = fbm(size, std::max(2.0, scale * 2.0), 3, detail::hashSeed(seed, 6));
  std::vector<double> out(dirt.size());
  const double rib = std::max(4.0, scale / 2.0);
  const double boltStep = std::max(8.0, scale);
  const double boltR = boltStep * 0.12;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const std::size_t idx = static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                              static_cast<std::size_t>(x);
      const double ribs = std::sin(2.0 * std::numbers::pi * y / rib);
      double v = 0.6 * (ribs > 0.6 ? 1.0 : ribs < -0.6 ? -1.0 : ribs) + 0.5 * dirt[idx];
      const double bx = std::fmod(x + 0.5, boltStep) - boltStep / 2;
      const double by = std::fmod(y + 0.5 + boltStep / 4, boltStep) - boltStep / 2;
      const double r = std::sqrt(bx * bx + by * by);
      if (r < boltR) v = 1.4 - 2.5 * r / boltR;
      if (blotch[idx] > 0.35) v -= 1.2 * (blotch[idx] - 0.35) / 0.65 + 0.3;
      out[idx] = v;
    }
  }
  return out;
}

GrayImage normalise(const std::vector<double>& v, int size) {
  double sum = 0.0;
  double sq = 0.0;
  for (double x : v) {
    sum += x;
    sq += x * x;
  }
  const double n = static_cast<double>(v.size());
  const double mean = sum / n;
  const double sd = std::sqrt(std::max(1e-12, sq / n - mean * mean));
  GrayImage out(size, size);
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.data()[i] = clampByte(128.0 + 45.0 * (v[i] - mean) / sd);
  }
  return out;
}

}  // namespace

void TextureSpec::validate() const {
  if (!isPow2(size) || size < 8 || size > 2048) {
    throw InvalidArgument("texture size " + std::to_string(size) +
                          " must be a power of two in [8, 2048]");
  }
  if (mean > 255.0)
    throw InvalidArgument("texture mean " + std::to_string(mean) + " must be <= 255");
  if (highpass < 0 || highpass > size / 2) {
    throw InvalidArgument("texture highpass " + std::to_string(highpass) +
                          " texels must be in [0, size/2=" + std::to_string(size / 2) + "]");
  }
  if (!(contrast >= 0.0) || !std::isfinite(contrast)) {
    throw InvalidArgument("texture contrast " + std::to_string(contrast) + " must be >= 0");
  }
  if (file.empty()) {
    if (procedural != "fbm" && procedural != "cells" && procedural != "flat" &&
        procedural != "stripes") {
      throw InvalidArgument("procedural texture '" + procedural +
                            "' is not one of fbm, cells, flat, stripes");
    }
    if (!(scale >= 2.0) || scale > size) {
      throw InvalidArgument("texture scale " + formatNumber(scale) +
                            " must be in [2, size=" + std::to_string(size) + "]");
    }
    if (octaves < 1 || octaves > 10) {
      throw InvalidArgument("texture octaves " + std::to_string(octaves) + " must be in [1, 10]");
    }
  }
}

GrayImage resampleImage(const GrayImage& src, int width, int height) {
  if (src.empty() || width <= 0 || height <= 0) {
    throw InvalidArgument("resampleImage: cannot resample " + toString(src.size()) + " to " +
                          toString(Size{width, height}));
  }
  if (src.width() == width && src.height() == height) return src;
  GrayImage out(width, height);
  const double sx = static_cast<double>(src.width()) / width;
  const double sy = static_cast<double>(src.height()) / height;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double v = 0.0;
      if (sx >= 1.0 && sy >= 1.0) {  // area average of the covered source rectangle
        const double x0 = x * sx;
        const double x1 = x0 + sx;
        const double y0 = y * sy;
        const double y1 = y0 + sy;
        double w = 0.0;
        for (int j = static_cast<int>(y0);
             j < std::min(src.height(), static_cast<int>(std::ceil(y1))); ++j) {
          const double wy = std::min(y1, j + 1.0) - std::max(y0, static_cast<double>(j));
          for (int i = static_cast<int>(x0);
               i < std::min(src.width(), static_cast<int>(std::ceil(x1))); ++i) {
            const double wx = std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i));
            v += wx * wy * src(i, j);
            w += wx * wy;
          }
        }
        v /= w;
      } else {  // bilinear
        const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, src.width() - 1.0);
        const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, src.height() - 1.0);
        const int i = std::min(static_cast<int>(fx), src.width() - 2 < 0 ? 0 : src.width() - 2);
        const int j = std::min(static_cast<int>(fy), src.height() - 2 < 0 ? 0 : src.height() - 2);
        const int i1 = std::min(i + 1, src.width() - 1);
        const int j1 = std::min(j + 1, src.height() - 1);
        const double ax = fx - i;
        const double ay = fy - j;
        const double top = src(i, j) + ax * (src(i1, j) - src(i, j));
        const double bot = src(i, j1) + ax * (src(i1, j1) - src(i, j1));
        v = top + ay * (bot - top);
      }
      out(x, y) = clampByte(v);
    }
  }
  return out;
}

GrayImage highpassImage(const GrayImage& img, int radius) {
  const int W = img.width();
  const int H = img.height();
  const int n = 2 * radius + 1;
  std::vector<double> tmp(static_cast<std::size_t>(W) * static_cast<std::size_t>(H));
  std::vector<double> blur(tmp.size());
  const auto at = [&](std::vector<double>& v, int x, int y) -> double& {
    return v[static_cast<std::size_t>(y) * static_cast<std::size_t>(W) +
             static_cast<std::size_t>(x)];
  };
  const auto wrap = [](int i, int m) { return ((i % m) + m) % m; };
  for (int y = 0; y < H; ++y) {  // horizontal running sums, wrapping
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k) sum += img(wrap(k, W), y);
    for (int x = 0; x < W; ++x) {
      at(tmp, x, y) = sum / n;
      sum += img(wrap(x + radius + 1, W), y) - img(wrap(x - radius, W), y);
    }
  }
  for (int x = 0; x < W; ++x) {  // vertical
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k) sum += at(tmp, x, wrap(k, H));
    for (int y = 0; y < H; ++y) {
      at(blur, x, y) = sum / n;
      sum += at(tmp, x, wrap(y + radius + 1, H)) - at(tmp, x, wrap(y - radius, H));
    }
  }
  const double N = static_cast<double>(W) * H;
  double m = 0.0;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) m += img(x, y);
  }
  m /= N;
  double v0 = 0.0;
  double v1 = 0.0;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const double d = img(x, y) - at(blur, x, y);
      v0 += (img(x, y) - m) * (img(x, y) - m);
      v1 += d * d;
    }
  }
  const double k = v1 > 0.0 ? std::sqrt(v0 / v1) : 0.0;
  GrayImage out(W, H);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) out(x, y) = clampByte(m + k * (img(x, y) - at(blur, x, y)));
  }
  return out;
}

GrayImage makeSeamless(const GrayImage& img) {
  const int W = img.width();
  const int H = img.height();
  double sum = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(img.size().area()); ++i)
    sum += img.data()[i];
  const double m = sum / static_cast<double>(img.size().area());
  GrayImage out(W, H);
  for (int y = 0; y < H; ++y) {
    const double sy = std::sin(std::numbers::pi * (y + 0.5) / H);
    const double wy = sy * sy;
    const int y2 = (y + H / 2) % H;
    for (int x = 0; x < W; ++x) {
      const double sx = std::sin(std::numbers::pi * (x + 0.5) / W);
      const double wx = sx * sx;
      const int x2 = (x + W / 2) % W;
      const double w[4] = {wx * wy, (1 - wx) * wy, wx * (1 - wy), (1 - wx) * (1 - wy)};
      const double v[4] = {img(x, y) - m, img(x2, y) - m, img(x, y2) - m, img(x2, y2) - m};
      double num = 0.0;
      double den = 0.0;
      for (int k = 0; k < 4; ++k) {
        num += w[k] * v[k];
        den += w[k] * w[k];
      }
      out(x, y) = clampByte(m + num / std::sqrt(den));
    }
  }
  return out;
}

GrayImage makeTextureImage(const TextureSpec& spec, const DataPath& path) {
  spec.validate();
  GrayImage img;
  if (!spec.file.empty()) {
    img = resampleImage(imageio::readGrayImage(path.find(spec.file)), spec.size, spec.size);
    if (spec.seamless) img = makeSeamless(img);
  } else if (spec.procedural == "fbm") {
    img = normalise(fbm(spec.size, spec.scale, spec.octaves, spec.seed), spec.size);
  } else if (spec.procedural == "cells") {
    img = normalise(cells(spec.size, spec.scale, spec.octaves, spec.seed), spec.size);
  } else if (spec.procedural == "stripes") {
    img = normalise(stripes(spec.size, spec.scale, spec.octaves, spec.seed), spec.size);
  } else {  // flat: faint noise only
    GrayImage n = normalise(fbm(spec.size, spec.scale, spec.octaves, spec.seed), spec.size);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n.size().area()); ++i) {
      n.data()[i] = clampByte(128.0 + 0.06 * (n.data()[i] - 128.0));
    }
    img = std::move(n);
  }
  if (spec.highpass > 0) img = highpassImage(img, spec.highpass);
  if (spec.mean >= 0.0 || spec.contrast != 1.0) {
    double sum = 0.0;
    const std::size_t n = static_cast<std::size_t>(img.size().area());
    for (std::size_t i = 0; i < n; ++i) sum += img.data()[i];
    const double m = sum / static_cast<double>(n);
    const double target = spec.mean >= 0.0 ? spec.mean : m;
    for (std::size_t i = 0; i < n; ++i) {
      img.data()[i] = clampByte(target + spec.contrast * (img.data()[i] - m));
    }
  }
  return img;
}

MipTexture::MipTexture(const GrayImage& image) {
  if (!isPow2(image.width()) || !isPow2(image.height()) || image.width() < 2 ||
      image.height() < 2 || image.width() > 4096 || image.height() > 4096) {
    throw SizeError("texture size " + toString(image.size()) +
                    " must have sides that are powers of two in [2, 4096]");
  }
  levels_.push_back(image);
  while (levels_.back().width() > 1 || levels_.back().height() > 1) {
    const GrayImage& p = levels_.back();
    const int w = std::max(1, p.width() / 2);
    const int h = std::max(1, p.height() / 2);
    const int fx = p.width() / w;   // 1 or 2
    const int fy = p.height() / h;  // 1 or 2
    GrayImage next(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        int s = 0;
        for (int j = 0; j < fy; ++j) {
          for (int i = 0; i < fx; ++i) s += p(x * fx + i, y * fy + j);
        }
        const int n = fx * fy;
        next(x, y) = static_cast<std::uint8_t>((s + n / 2) / n);
      }
    }
    levels_.push_back(std::move(next));
  }
  for (const GrayImage& l : levels_) {
    offsets_.push_back(static_cast<std::uint32_t>(packed_.size()));
    std::vector<std::uint32_t> words(static_cast<std::size_t>(l.size().area()));
    const int w = l.width();
    const int h = l.height();
    for (int y = 0; y < h; ++y) {
      const int y1 = (y + 1) & (h - 1);
      for (int x = 0; x < w; ++x) {
        const int x1 = (x + 1) & (w - 1);
        words[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
              static_cast<std::size_t>(x)] = static_cast<std::uint32_t>(l(x, y)) |
                                             (static_cast<std::uint32_t>(l(x1, y)) << 8) |
                                             (static_cast<std::uint32_t>(l(x, y1)) << 16) |
                                             (static_cast<std::uint32_t>(l(x1, y1)) << 24);
      }
    }
    packed_.insert(packed_.end(), words.begin(), words.end());
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(image.size().area()); ++i) {
    sum += image.data()[i];
  }
  mean_ = sum / static_cast<double>(image.size().area());
}

double MipTexture::sampleBilinear(double s, double t, int l) const {
  l = std::clamp(l, 0, levels() - 1);
  const GrayImage& im = level(l);
  const double scale = std::ldexp(1.0, -l);
  const double u = s * scale - 0.5;
  const double v = t * scale - 0.5;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int i = static_cast<int>(static_cast<long long>(fu) & (im.width() - 1));
  const int j = static_cast<int>(static_cast<long long>(fv) & (im.height() - 1));
  const int i1 = (i + 1) & (im.width() - 1);
  const int j1 = (j + 1) & (im.height() - 1);
  const double ax = u - fu;
  const double ay = v - fv;
  const double top = im(i, j) + ax * (im(i1, j) - im(i, j));
  const double bot = im(i, j1) + ax * (im(i1, j1) - im(i, j1));
  return top + ay * (bot - top);
}

double MipTexture::sampleTrilinear(double s, double t, double lod) const {
  const double maxLod = levels() - 1.0;
  lod = std::clamp(lod, 0.0, maxLod);
  const int l0 = static_cast<int>(std::floor(lod));
  const double f = lod - l0;
  const double a = sampleBilinear(s, t, l0);
  if (f == 0.0 || l0 + 1 >= levels()) return a;
  return a + f * (sampleBilinear(s, t, l0 + 1) - a);
}

}  // namespace vsr::sim
