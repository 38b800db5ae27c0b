// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Template search over a sign image: the packed XOR/popcount correlator of the paper.
///
/// \code
///   vsr::SignFrontEnd frontEnd;                          // 128x120, DoG 10/14
///   vsr::SignImage ref = frontEnd.process(vsr::view(reference));
///   vsr::SignTemplate t = vsr::SignTemplate::cut(ref, 64, 60);   // 32x32 at the centre
///   vsr::SignImage cur = frontEnd.process(vsr::view(current));
///   vsr::Correlator correlator;
///   vsr::Match m = correlator.search(t, cur);
///   // m.position: where the anchor is now (sub-pixel); m.best.score out of m.maxScore (1024)
/// \endcode
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/correlate/match.h"
#include "vsrover/correlate/sign_template.h"
#include "vsrover/correlate/surface_kernel.h"
#include "vsrover/signal/sign_image.h"

namespace vsr {

/// Options of one search.
struct SearchOptions {
  /// Anchor positions to search, in sign-image pixels. std::nullopt (default): every position
  /// where the template fits inside the image. A window is clipped to those positions and the
  /// clipped window is reported in Match::searched; a window with no valid position is an error.
  std::optional<Rect> window;
  /// Exclusion radius around the best peak for the second peak (Chebyshev distance, pixels).
  /// 0 (default): max(2, max(template width, height) / 4), i.e. 8 for 32x32.
  int exclusionRadius = 0;
  /// Sub-pixel method. Default: kEquiangular (sign-correlation peaks are cone-shaped; the
  /// accuracy tests measure both).
  SubpixelMethod subpixel = SubpixelMethod::kEquiangular;

  /// Throws vsr::InvalidArgument for a negative radius or an empty window.
  void validate() const;
};

/// Searches templates in sign images. Holds the kernel choice and scratch memory (no allocation
/// once warmed up to the largest search) and the surface of the last search. Not thread-safe:
/// use one per thread.
class Correlator {
 public:
  /// \throws vsr::InvalidArgument when \p kernel is not available on this machine.
  explicit Correlator(Kernel kernel = Kernel::kAuto);

  /// The concrete kernel in use (never kAuto).
  [[nodiscard]] Kernel kernel() const { return kernel_; }

  /// Finds \p templ in \p image.
  /// \throws vsr::SizeError when the template is larger than the image or the window holds no
  /// valid position; vsr::InvalidArgument when template and image were made with different DoG
  /// windows or resolutions, or for invalid options.
  Match search(const SignTemplate& templ, const SignImage& image,
               const SearchOptions& options = {});

  /// Scores of the last search (empty before the first).
  [[nodiscard]] const CorrelationSurface& surface() const { return surface_; }

  /// Anchor positions at which \p templ fits inside \p image (empty if it is larger).
  static Rect validAnchors(const SignTemplate& templ, const SignImage& image);

 private:
  Kernel kernel_;
  SurfaceScratch scratch_;
  CorrelationSurface surface_;
  std::vector<std::int32_t> rowMax_;  // per-row maxima of the last surface
};

}  // namespace vsr
