// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Disparity -> range models, as calibrated by vsr-calibrate (the paper's two):
///
/// - **inverse**: disparity linear in 1/range, `d = a / Z + d0`, i.e. `Z = a / (d - d0)`. For
///   ideal parallel pinhole cameras `a = f * baseline` (pixels * metres) and `d0 = 0`; `d0` takes
///   up a small convergence of the cameras (the disparity of a target at infinity).
/// - **poly4**: range as a 4th-degree polynomial of disparity, `Z = sum_k c_k t^k` with the
///   normalised disparity `t = (d - centre) / scale` (for conditioning; centre and scale are set
///   by the fit from the calibrated disparities).
///
/// A model knows the disparity range it was calibrated over and refuses to extrapolate far
/// beyond it, and it carries the parameter covariance and the disparity noise found by the fit,
/// from which every estimate gets a range sigma:
///
///     sigma_Z^2 = (dZ/dd * sigma_d)^2 + g^T C g,   g = dZ/dparams
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vsr {

/// The two model families.
enum class RangeModelKind {
  kInverse,  ///< Z = a / (d - d0); parameters [a, d0].
  kPoly4,    ///< Z = sum_k c_k t^k, t = (d - centre) / scale; parameters [c0 .. c4].
};

/// "inverse" or "poly4"; parseRangeModelKind() throws vsr::InvalidArgument otherwise.
std::string rangeModelName(RangeModelKind kind);
RangeModelKind parseRangeModelKind(const std::string& name);

/// Why an estimate is (in)valid.
enum class RangeStatus {
  kOk,              ///< Inside the calibrated disparity range.
  kExtrapolated,    ///< Outside the calibrated range but within the allowed margin (flagged).
  kOutOfRange,      ///< Too far outside the calibrated range: refused (range is NaN).
  kBeyondInfinity,  ///< Inverse model with d <= d0: the point is "further than infinity".
  kInvalidInput,    ///< Disparity not finite.
};

/// "ok", "extrapolated", "out-of-range", "beyond-infinity", "invalid-input".
std::string rangeStatusName(RangeStatus s);

/// A range from a disparity.
struct RangeEstimate {
  bool valid = false;  ///< kOk or kExtrapolated (a usable range).
  RangeStatus status = RangeStatus::kInvalidInput;
  bool extrapolated = false;  ///< Outside the calibrated disparity range.
  double range = 0.0;         ///< Metres (NaN when refused).
  double sigma = 0.0;         ///< One-sigma range uncertainty, metres (NaN when refused).
  std::string reason;         ///< Explanation when not kOk.
};

/// A fitted model (see the file comment). Built by the fit (range_fit.h) or read from a
/// calibration file; every constructor checks the parameters and the monotonicity.
class RangeModel {
 public:
  RangeModel() = default;

  /// \param params         [a, d0] (inverse) or [c0..c4] (poly4).
  /// \param covariance     parameter covariance (params.size() square).
  /// \param disparitySigma disparity measurement noise, full-resolution pixels (>= 0).
  /// \param calibratedMin, calibratedMax  disparity range the model was fitted over.
  /// \param centre, scale  normalisation of poly4 (ignored for inverse; scale > 0).
  /// \param extrapolationMargin  fraction of the calibrated span allowed outside it (flagged
  ///                       kExtrapolated); beyond that an estimate is refused. >= 0.
  /// \throws vsr::InvalidArgument for bad values, and when the model is not monotonic
  ///         (range not strictly decreasing with disparity, or not positive) over the
  ///         calibrated range widened by the margin.
  RangeModel(RangeModelKind kind, std::vector<double> params, Eigen::MatrixXd covariance,
             double disparitySigma, double calibratedMin, double calibratedMax, double centre,
             double scale, double extrapolationMargin);

  [[nodiscard]] bool empty() const { return params_.empty(); }
  [[nodiscard]] RangeModelKind kind() const { return kind_; }
  [[nodiscard]] const std::vector<double>& params() const { return params_; }
  [[nodiscard]] const Eigen::MatrixXd& covariance() const { return covariance_; }
  [[nodiscard]] double disparitySigma() const { return disparitySigma_; }
  [[nodiscard]] double calibratedMin() const { return dMin_; }
  [[nodiscard]] double calibratedMax() const { return dMax_; }
  [[nodiscard]] double centre() const { return centre_; }
  [[nodiscard]] double scale() const { return scale_; }
  [[nodiscard]] double extrapolationMargin() const { return margin_; }
  /// Disparities accepted with the kExtrapolated flag: the calibrated range widened by the
  /// margin (for the inverse model the low end never goes below d0).
  [[nodiscard]] double acceptedMin() const;
  [[nodiscard]] double acceptedMax() const;

  /// The model's range at disparity \p d, no checks (NaN at the inverse model's pole).
  [[nodiscard]] double rangeAt(double d) const;
  /// dZ/dd at \p d.
  [[nodiscard]] double slopeAt(double d) const;
  /// dZ/dparams at \p d.
  [[nodiscard]] Eigen::VectorXd gradientAt(double d) const;
  /// Disparity of a target at \p range metres (inverse: closed form; poly4: bisection over the
  /// accepted range; NaN when outside it). +inf range gives d0 for the inverse model.
  [[nodiscard]] double disparityAt(double range) const;

  /// The checked estimate at \p d, with sigma and the extrapolation flag.
  [[nodiscard]] RangeEstimate estimate(double d) const;

  /// One line, e.g. "inverse: Z = 320.8 / (d - 0.98)".
  [[nodiscard]] std::string formula() const;

 private:
  RangeModelKind kind_ = RangeModelKind::kInverse;
  std::vector<double> params_;
  Eigen::MatrixXd covariance_;
  double disparitySigma_ = 0.0;
  double dMin_ = 0.0;
  double dMax_ = 0.0;
  double centre_ = 0.0;
  double scale_ = 1.0;
  double margin_ = 0.1;
};

}  // namespace vsr
