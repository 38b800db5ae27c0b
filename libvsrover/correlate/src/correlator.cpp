// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/correlator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

std::string dogText(const DogOptions& d) {
  return std::to_string(d.inner) + "/" + std::to_string(d.outer);
}

void checkCompatible(const SignTemplate& t, const SignImage& image) {
  if (t.empty()) throw InvalidArgument("correlator: the template is empty");
  if (image.empty()) throw InvalidArgument("correlator: the sign image is empty");
  if (!(t.info().dog == image.info().dog)) {
    throw InvalidArgument("correlator: template made with DoG windows " + dogText(t.info().dog) +
                          " cannot be searched in an image made with " + dogText(image.info().dog));
  }
  if (std::abs(t.scaleX() - image.scaleX()) > 1e-9 ||
      std::abs(t.scaleY() - image.scaleY()) > 1e-9) {
    throw InvalidArgument("correlator: template at " + std::to_string(t.scaleX()) + "x" +
                          std::to_string(t.scaleY()) +
                          " camera pixels per pixel cannot be searched in an image at " +
                          std::to_string(image.scaleX()) + "x" + std::to_string(image.scaleY()));
  }
  if (t.width() > image.width() || t.height() > image.height()) {
    throw SizeError("correlator: template " + toString(t.size()) + " is larger than the " +
                    toString(image.size()) + " sign image");
  }
}

// Offset of the vertex from the centre sample, in [-0.5, 0.5].
double refine(SubpixelMethod method, double left, double centre, double right) {
  switch (method) {
    case SubpixelMethod::kNone: return 0.0;
    case SubpixelMethod::kParabola: {
      const double denom = left - 2.0 * centre + right;
      return denom < 0.0 ? 0.5 * (left - right) / denom : 0.0;
    }
    case SubpixelMethod::kEquiangular: {
      const double rise = right >= left ? centre - left : centre - right;
      return rise > 0.0 ? 0.5 * (right - left) / rise : 0.0;
    }
  }
  return 0.0;
}

bool isLocalMax(const Image<std::int32_t>& s, int i, int j) {
  const std::int32_t v = s(i, j);
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int x = i + di;
      const int y = j + dj;
      if ((di != 0 || dj != 0) && x >= 0 && y >= 0 && x < s.width() && y < s.height() &&
          s(x, y) > v) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::string subpixelMethodName(SubpixelMethod m) {
  switch (m) {
    case SubpixelMethod::kNone: return "none";
    case SubpixelMethod::kParabola: return "parabola";
    case SubpixelMethod::kEquiangular: return "equiangular";
  }
  return "unknown";
}

SubpixelMethod parseSubpixelMethod(const std::string& name) {
  for (auto m : {SubpixelMethod::kNone, SubpixelMethod::kParabola, SubpixelMethod::kEquiangular}) {
    if (name == subpixelMethodName(m)) return m;
  }
  throw InvalidArgument("unknown sub-pixel method '" + name +
                        "' (expected none, parabola or equiangular)");
}

void SearchOptions::validate() const {
  if (exclusionRadius < 0) {
    throw InvalidArgument("search: exclusion radius " + std::to_string(exclusionRadius) +
                          " is negative");
  }
  if (window && window->empty()) {
    throw InvalidArgument("search: window " + toString(*window) + " is empty");
  }
}

Correlator::Correlator(Kernel kernel) : kernel_(kernel == Kernel::kAuto ? bestKernel() : kernel) {
  if (!kernelAvailable(kernel_)) {
    throw InvalidArgument("correlator kernel '" + std::string(kernelName(kernel_)) +
                          "' is not available on this machine");
  }
}

Rect Correlator::validAnchors(const SignTemplate& templ, const SignImage& image) {
  if (templ.width() > image.width() || templ.height() > image.height()) return Rect{};
  return Rect{templ.anchorOffsetX(), templ.anchorOffsetY(), image.width() - templ.width() + 1,
              image.height() - templ.height() + 1};
}

Match Correlator::search(const SignTemplate& templ, const SignImage& image,
                         const SearchOptions& options) {
  options.validate();
  checkCompatible(templ, image);
  const Rect valid = validAnchors(templ, image);
  const Rect window = options.window ? options.window->intersect(valid) : valid;
  if (window.empty()) {
    throw SizeError("correlator: search window " + toString(*options.window) +
                    " holds no position where the " + toString(templ.size()) +
                    " template fits in the " + toString(image.size()) +
                    " image (valid anchors: " + toString(valid) + ")");
  }

  surface_.anchors = window;
  surface_.maxScore = templ.maxScore();
  surface_.scores.reshape(window.width, window.height);  // the kernel writes every score
  SurfaceJob job;
  job.image = BitPlane{image.signRow(0), image.wordsPerRow(), image.width(), image.height()};
  job.templ = BitPlane{templ.row(0), templ.chunksPerRow(), templ.width(), templ.height()};
  job.x0 = window.x - templ.anchorOffsetX();
  job.y0 = window.y - templ.anchorOffsetY();
  job.nx = window.width;
  job.ny = window.height;
  job.scores = surface_.scores.data();
  scoreSurface(job, scratch_, kernel_);

  const Image<std::int32_t>& s = surface_.scores;
  const std::int32_t* data = s.data();
  const int w = s.width();
  const int h = s.height();
  // One pass of row maxima (a vectorised loop; std::max_element is not), then the first
  // position of the maximum in the first row that has it. The row maxima also let the
  // second-peak scan skip rows.
  rowMax_.resize(static_cast<std::size_t>(h));
  for (int j = 0; j < h; ++j) {
    const std::int32_t* row = data + static_cast<std::ptrdiff_t>(j) * w;
    std::int32_t top = row[0];
    for (int i = 1; i < w; ++i) top = std::max(top, row[i]);
    rowMax_[static_cast<std::size_t>(j)] = top;
  }
  const auto bestRow =
      static_cast<int>(std::max_element(rowMax_.begin(), rowMax_.end()) - rowMax_.begin());
  const std::int32_t* bestRowData = data + static_cast<std::ptrdiff_t>(bestRow) * w;
  const int bi = static_cast<int>(
      std::find(bestRowData, bestRowData + w, rowMax_[static_cast<std::size_t>(bestRow)]) -
      bestRowData);
  const int bj = bestRow;
  const int bestAt = bj * w + bi;
  Match m;
  m.searched = window;
  m.maxScore = templ.maxScore();
  m.best = Peak{window.x + bi, window.y + bj, data[bestAt]};
  m.exclusionRadius = options.exclusionRadius > 0
                          ? options.exclusionRadius
                          : std::max(2, std::max(templ.width(), templ.height()) / 4);
  // Second peak: highest local maximum outside the exclusion square. The cheap score test comes
  // first, so the neighbourhood test runs only for the few values that beat the running best.
  const int r = m.exclusionRadius;
  std::int32_t secondScore = -1;
  for (int j = 0; j < h; ++j) {
    if (rowMax_[static_cast<std::size_t>(j)] <= secondScore) continue;
    const std::int32_t* row = data + static_cast<std::ptrdiff_t>(j) * w;
    const bool nearRow = std::abs(j - bj) <= r;
    for (int i = 0; i < w; ++i) {
      if (row[i] <= secondScore) continue;
      if (nearRow && std::abs(i - bi) <= r) continue;
      if (isLocalMax(s, i, j)) {
        secondScore = row[i];
        m.second = Peak{window.x + i, window.y + j, row[i]};
      }
    }
  }

  m.position = Point2d{static_cast<double>(m.best.x), static_cast<double>(m.best.y)};
  m.refinedX = bi > 0 && bi + 1 < s.width() && options.subpixel != SubpixelMethod::kNone;
  m.refinedY = bj > 0 && bj + 1 < s.height() && options.subpixel != SubpixelMethod::kNone;
  if (m.refinedX) m.position.x += refine(options.subpixel, s(bi - 1, bj), s(bi, bj), s(bi + 1, bj));
  if (m.refinedY) m.position.y += refine(options.subpixel, s(bi, bj - 1), s(bi, bj), s(bi, bj + 1));
  return m;
}

}  // namespace vsr
