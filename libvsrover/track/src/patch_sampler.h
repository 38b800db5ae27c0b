// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: grey patches stored with an integral table, resampled into sign templates
// for any roll and scale.
#pragma once

#include <cstdint>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/correlate/sign_template.h"
#include "vsrover/signal/dog.h"
#include "vsrover/signal/sign_image.h"

namespace vsr::detail {

// A rectangle of a grey image (any resolution: a full-resolution crop or a subsampled image),
// with the summed-area table that gives the exact mean of any axis-aligned box, at fractional
// positions, of the piecewise-constant image. Coordinates are those of the camera image
// (full-resolution pixel centres at integers): source pixel (i, j) covers camera
// [edgeX + i * pixelX, edgeX + (i + 1) * pixelX) - 0.5 horizontally (likewise vertically).
class PatchSource {
 public:
  PatchSource() = default;

  // Copies \p r of \p image (clipped to it; must overlap it). \p pixelX, \p pixelY: camera
  // pixels per image pixel; \p edgeX, \p edgeY: camera edge coordinate of the image's pixel
  // (0, 0) left/top edge (0 for a whole image).
  void capture(const GrayView& image, const Rect& r, double pixelX = 1.0, double pixelY = 1.0,
               double edgeX = 0.0, double edgeY = 0.0);

  [[nodiscard]] bool empty() const { return width_ == 0; }
  // Camera-coordinate extent covered (centre coordinates): [x0, x1] x [y0, y1].
  [[nodiscard]] double x0() const { return edgeX_ - 0.5; }
  [[nodiscard]] double x1() const { return edgeX_ + width_ * pixelX_ - 0.5; }
  [[nodiscard]] double y0() const { return edgeY_ - 0.5; }
  [[nodiscard]] double y1() const { return edgeY_ + height_ * pixelY_ - 0.5; }

  // Mean grey level over the camera box centred at (cx, cy) of size w x h camera pixels. Boxes
  // narrower than one source pixel are widened to one, which is bilinear interpolation (a fast
  // path computes it from the pixels); boxes crossing the edge of the patch are clipped to it
  // (nearest edge value when fully outside).
  [[nodiscard]] double boxMean(double cx, double cy, double w, double h) const;

  // Means of the nx x ny boxes of size pitchX x pitchY (camera pixels) tiling the plane, the
  // first centred at camera point (cx0, cy0), rounded into `out` (row stride `stride`). Shared box
  // corners make it ~4x cheaper than boxMean() per box. Returns false (and writes nothing) when
  // the grid leaves the patch or the boxes are smaller than a source pixel: use boxMean() then.
  bool gridMeans(double cx0, double cy0, double pitchX, double pitchY, int nx, int ny,
                 std::uint8_t* out, std::ptrdiff_t stride) const;

  // Camera pixels per source pixel.
  [[nodiscard]] double pixelX() const { return pixelX_; }
  [[nodiscard]] double pixelY() const { return pixelY_; }

 private:
  [[nodiscard]] double bilinear(double u, double v) const;
  // Integral at fractional source coordinates (u, v) in [0, width] x [0, height].
  [[nodiscard]] double integral(double u, double v) const;
  static void clipInterval(double& a, double& b, double n);

  int width_ = 0;
  int height_ = 0;
  double pixelX_ = 1.0;
  double pixelY_ = 1.0;
  double edgeX_ = 0.0;
  double edgeY_ = 0.0;
  std::vector<std::uint8_t> pixels_;  // width x height
  std::vector<std::int64_t> sums_;    // (width + 1) x (height + 1)
};

// Geometry of one correlation level: camera pixels per sign pixel, DoG, weak threshold,
// template size.
struct LevelGeometry {
  double pixelX = 1.0;
  double pixelY = 1.0;
  DogOptions dog;
  double weakThreshold = 0.0;
  Size templateSize{32, 32};
};

// Scratch buffers reused between builds.
struct BuildScratch {
  GrayImage grey;
  Image<std::int32_t> dog;
};

// Builds the template of \p g.templateSize whose anchor pixel is centred on camera point
// \p centre of \p source, as the current view would see it when the content is magnified by
// \p scale and rolled by \p rollDeg (counter-clockwise on screen) about that point. \p like is a
// sign image of the level (gives DoG, resolution and whether there is a weak mask).
SignTemplate buildTemplate(const PatchSource& source, Point2d centre, double scale, double rollDeg,
                           const LevelGeometry& g, const SignImage& like, BuildScratch& scratch);

// Half extent (camera pixels, x and y) of the source area buildTemplate() reads for scales down
// to \p minScale and rolls up to \p maxRollDeg.
Point2d sourceHalfExtent(const LevelGeometry& g, double minScale, double maxRollDeg);

}  // namespace vsr::detail
