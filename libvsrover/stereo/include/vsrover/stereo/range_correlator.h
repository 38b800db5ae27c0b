// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The range correlator: a template around the tracked point of the left image, searched along
/// the epipolar band of the right image. Its output is a disparity in **full-resolution pixels**
/// (camera pixels, whatever the working resolution), which a RangeModel turns into a range.
///
/// \code
///   vsr::RangeCorrelator rc;                         // 128x120, DoG 10/14, 32x32 template
///   rc.setImages(vsr::view(left), vsr::view(right)); // front end once per stereo pair
///   vsr::DisparityMeasurement m = rc.measure({321.5, 240.0});
///   if (m.valid) std::cout << m.disparity << " px\n";
/// \endcode
///
/// Disparity convention: d = x_left - x_right (positive for points at a finite range in front of
/// parallel cameras, zero at infinity). The search covers d in [minDisparity, maxDisparity] and a
/// vertical offset y_right - y_left in [-verticalTolerance, +verticalTolerance].
#pragma once

#include <optional>
#include <string>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/correlate/texture.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr {

/// Settings of the range correlator. Disparities and tolerances are in full-resolution pixels.
struct RangeCorrelatorOptions {
  /// Front end (subsampling, DoG). Default: the paper's 128x120 and 10/14. Set
  /// `frontEnd.subsample = std::nullopt` for the full-resolution mode (precise at long range).
  FrontEndOptions frontEnd;
  /// Template size in working (sign-image) pixels. Default 32x32 (the paper's).
  Size templateSize{32, 32};
  /// Smallest disparity searched, full-resolution pixels. Default -8 (allows cameras that
  /// diverge slightly: their distant disparity is negative).
  double minDisparity = -8.0;
  /// Largest disparity searched, full-resolution pixels (> minDisparity). Default 256: with
  /// the paper's cameras (28 deg over 640 px, 25 cm baseline) ranges down to ~1.25 m.
  double maxDisparity = 256.0;
  /// Largest vertical offset between the images searched, full-resolution rows, >= 0.
  /// Default 8 (2 rows at 128x120 from 640x480): roughly aligned cameras.
  double verticalTolerance = 8.0;
  /// Minimum normalised score (best / perfect) for a valid measurement, in [0.5, 1]. Default
  /// 0.6; unrelated patterns score 0.5.
  double minScore = 0.6;
  /// Minimum uniqueness margin (best - second peak) / perfect score, in [0, 0.5]. Default 0.02
  /// (20 bits of a 32x32 template).
  double minMargin = 0.02;
  /// Require the left template to pass the texture test. Default true.
  bool requireTexture = true;
  /// Texture thresholds for the template.
  TextureOptions texture;
  /// Sub-pixel method along the band. Default equiangular (cone-shaped sign peaks).
  SubpixelMethod subpixel = SubpixelMethod::kEquiangular;
  /// Relative roll of the right camera (degrees, counter-clockwise on screen in the right
  /// image); the right image is rotated back by it before correlation. Default 0. Set from the
  /// calibration (StereoCalibration::rollDeg).
  double rollDeg = 0.0;

  /// Throws vsr::InvalidArgument naming the bad field and its allowed range.
  void validate() const;

  /// The full-resolution preset: no subsampling, DoG 4/8 (camera pixels: finer texture than
  /// 10/14, which leaves smooth surfaces such as brick below the texture threshold at full
  /// resolution), a 48x48 template (steadier than 32x32 on real imagery), the rest default.
  static RangeCorrelatorOptions fullResolution();
};

/// Why a measurement is (in)valid.
enum class DisparityStatus {
  kOk,             ///< Valid.
  kOutsideImage,   ///< The template or the band does not fit in the images at this point.
  kLowTexture,     ///< The left template is not textured enough (see TextureOptions).
  kLowScore,       ///< Best score below minScore.
  kAmbiguous,      ///< Second peak too close to the best (margin below minMargin).
  kAtSearchLimit,  ///< Best peak on the end of the disparity range: the match may lie beyond.
};

/// "ok", "outside-image", "low-texture", "low-score", "ambiguous", "at-search-limit".
std::string disparityStatusName(DisparityStatus s);

/// One disparity measurement.
struct DisparityMeasurement {
  bool valid = false;  ///< status == kOk.
  DisparityStatus status = DisparityStatus::kOutsideImage;
  std::string reason;  ///< Human-readable explanation when invalid.
  /// x_left - x_right, full-resolution pixels, sub-pixel (NaN when no search was made).
  double disparity = 0.0;
  /// y_right - y_left of the match, full-resolution rows (after roll correction).
  double verticalOffset = 0.0;
  /// Where the template was cut (its anchor, snapped to the working grid), full-res pixels.
  Point2d left;
  /// Where the anchor was found in the (roll-corrected) right image, full-res pixels.
  Point2d right;
  double score = 0.0;     ///< best / perfect score.
  double margin = 0.0;    ///< (best - second) / perfect score (best / perfect without a second).
  double ratio = 0.0;     ///< second / best (0 without a second peak).
  TextureReport texture;  ///< Texture of the left template.
  Match match;            ///< Raw correlator result in working (sign-image) pixels.
};

/// Measures disparities at points of one stereo pair at a time. Not thread-safe.
class RangeCorrelator {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit RangeCorrelator(const RangeCorrelatorOptions& options = {});

  [[nodiscard]] const RangeCorrelatorOptions& options() const { return options_; }
  /// Changes the roll correction (takes effect at the next setImages()).
  void setRoll(double degrees);

  /// Runs the front end on a stereo pair (the right image roll-corrected first).
  /// \throws vsr::SizeError when the images differ in size or do not fit the front end.
  void setImages(const GrayView& left, const GrayView& right);
  /// Whether setImages() has been called.
  [[nodiscard]] bool hasImages() const { return !leftSigns_.empty(); }

  /// Measures the disparity of the left-image point \p leftPixel (full-resolution pixels) in
  /// the pair given to setImages(). Invalid points (outside the image, low texture, ...) give an
  /// invalid measurement with a reason, never an exception.
  /// \throws vsr::InvalidArgument when no images have been set.
  [[nodiscard]] DisparityMeasurement measure(Point2d leftPixel);

  /// Convenience: setImages() then measure().
  [[nodiscard]] DisparityMeasurement measure(const GrayView& left, const GrayView& right,
                                             Point2d leftPixel);

  /// Measures with a template of the caller's (e.g. the tracker's), searched in the right image
  /// of the last setImages(); \p anchor is the template anchor's left-image position in working
  /// pixels. The template must come from images like those (same DoG and resolution).
  [[nodiscard]] DisparityMeasurement measure(const SignTemplate& templ, Point2d anchor);

  /// The point of \p region (full-resolution left-image pixels) whose template is the most
  /// textured (highest strong fraction, then sign balance, then nearest the region centre),
  /// searched on a grid of \p step working pixels. std::nullopt when no template fits.
  [[nodiscard]] std::optional<Point2d> mostTexturedPoint(const Rect& region, int step = 2) const;

  /// Sign images of the last pair (the right one roll-corrected).
  [[nodiscard]] const SignImage& leftSigns() const { return leftSigns_; }
  [[nodiscard]] const SignImage& rightSigns() const { return rightSigns_; }
  /// Correlation scores of the last measurement's band.
  [[nodiscard]] const CorrelationSurface& surface() const { return correlator_.surface(); }

 private:
  RangeCorrelatorOptions options_;
  SignFrontEnd frontEnd_;
  Correlator correlator_;
  GrayImage rotated_;
  SignImage leftSigns_;
  SignImage rightSigns_;
};

}  // namespace vsr
