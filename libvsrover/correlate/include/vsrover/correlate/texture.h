// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Is a patch textured enough to track? The paper: the template "must exhibit sufficient
/// texture". Blank sand or sky has a DoG near zero everywhere, so its signs are noise (or all
/// zero, by the zero-DoG rule) and would match anywhere.
#pragma once

#include <optional>
#include <string>

namespace vsr {

/// Texture measures of a sign patch.
struct TextureReport {
  int pixels = 0;  ///< Pixels in the patch.
  /// Fraction of pixels whose |DoG| is above the weak threshold (their sign is stable);
  /// std::nullopt when the sign image had no weak mask.
  std::optional<double> strongFraction;
  /// 2 * min(ones, zeros) / pixels: 1 for an even mix of signs, 0 for a patch of one sign.
  double signBalance = 0.0;
};

/// Thresholds for accepting a patch as textured.
struct TextureOptions {
  /// Minimum TextureReport::strongFraction. Default 0.5: natural textures (gravel, grass, rock)
  /// score 0.8-1.0; blank or sensor-noise-only patches below 0.2.
  double minStrongFraction = 0.5;
  /// Minimum TextureReport::signBalance. Default 0.3.
  double minSignBalance = 0.3;

  /// Throws vsr::InvalidArgument unless both are in [0, 1].
  void validate() const;
};

/// The verdict on a patch, with the reason when it is refused.
struct TextureVerdict {
  bool textured = false;
  std::string reason;  ///< Empty when textured; otherwise names the measure and threshold.
};

/// Applies \p options to \p report. A report without a strong fraction is judged on the sign
/// balance alone.
TextureVerdict assessTexture(const TextureReport& report, const TextureOptions& options = {});

}  // namespace vsr
