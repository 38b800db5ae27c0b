// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Fitting range models to calibration targets with Ceres, with residuals, leave-one-out errors
/// and the checks that keep a bad calibration from being used.
///
/// - inverse: residual in disparity, `r = d_i - (a / Z_i + d0)`: the measurement noise is in
///   the disparity, and distant targets (Z = infinity, or >= distantRange) contribute `d_i - d0`.
/// - poly4: relative range residual, `r = (Z(d_i) - Z_i) / Z_i`, over the finite targets only
///   (a polynomial cannot reach infinity), by default under a monotonicity penalty
///   (RangeFitOptions::constrainMonotonic).
///
/// Both are solved by Ceres (dense QR, optionally under a robust loss) from the linear
/// least-squares solution; the parameter covariance (Ceres' Covariance, scaled by the residual
/// variance) and the disparity noise go into the model for per-estimate sigmas.
#pragma once

#include <string>
#include <vector>

#include "vsrover/stereo/range_model.h"

namespace vsr {

/// One calibration target: its measured disparity and distance.
struct RangeSample {
  std::string name;        ///< For messages and reports.
  double disparity = 0.0;  ///< Full-resolution pixels.
  double distance = 0.0;   ///< Metres; +infinity (or >= distantRange) for a distant target.
};

/// Robust loss applied to the residuals.
enum class RobustLoss { kNone, kHuber, kCauchy };

/// "none", "huber", "cauchy"; parseRobustLoss() throws vsr::InvalidArgument otherwise.
std::string robustLossName(RobustLoss loss);
RobustLoss parseRobustLoss(const std::string& name);

/// Options of the fit.
struct RangeFitOptions {
  RobustLoss loss = RobustLoss::kNone;  ///< Default none (plain least squares).
  /// Loss scale in residual units; 0 (default) means 0.5 px for the inverse model and 0.02
  /// (2 %) for poly4.
  double lossScale = 0.0;
  /// Stored in the model: fraction of the calibrated disparity span that may be extrapolated
  /// (flagged) before estimates are refused. Default 0.1.
  double extrapolationMargin = 0.1;
  /// Targets at or beyond this distance (metres) are distant: zero range information, used by
  /// the inverse model (as 1/Z = 0 when infinite) and for roll. Default 50.
  double distantRange = 50.0;
  /// poly4 only: fit under a penalty on any rise of range with disparity over the calibrated
  /// range plus the extrapolation margin (a plain quartic in d wiggles near the short-range end
  /// of a 2-10 m calibration: 1/d over a 5:1 span is not quartic). The result is still checked
  /// and refused if not monotonic. Default true; false gives the plain least-squares quartic.
  bool constrainMonotonic = true;
  /// Compute leave-one-out errors (one refit per finite target). Default true.
  bool leaveOneOut = true;

  /// Throws vsr::InvalidArgument naming the bad field.
  void validate() const;
};

/// Fit result for one target.
struct SampleFit {
  std::string name;
  double distance = 0.0;           ///< Measured, metres (inf for distant).
  double disparity = 0.0;          ///< Measured, full-resolution pixels.
  bool distant = false;            ///< At or beyond distantRange.
  bool used = false;               ///< Used by this model's fit (poly4 skips distant targets).
  double fittedRange = 0.0;        ///< Model range at the measured disparity (NaN if none).
  double rangeError = 0.0;         ///< fittedRange - distance, metres (NaN for distant).
  double relativeError = 0.0;      ///< rangeError / distance.
  double disparityResidual = 0.0;  ///< measured - model disparity at the distance, pixels.
  double looRange = 0.0;          ///< Range predicted by the fit without this target (NaN if none).
  double looError = 0.0;          ///< looRange - distance, metres.
  double looRelativeError = 0.0;  ///< looError / distance.
  bool looExtrapolated = false;   ///< The left-out target lay outside the others' range.
  std::string looNote;            ///< Why there is no leave-one-out figure, if there is none.
};

/// Quality figures of one fitted model (finite targets; errors in metres and relative).
struct RangeFitReport {
  RangeModelKind kind = RangeModelKind::kInverse;
  std::vector<SampleFit> samples;               ///< In order of distance.
  int used = 0;                                 ///< Targets used by the fit.
  double rmsError = 0.0, maxError = 0.0;        ///< |fitted - measured|, metres.
  double rmsRelative = 0.0, maxRelative = 0.0;  ///< Relative.
  int looCount = 0;                             ///< Targets with a leave-one-out figure.
  double looRmsError = 0.0, looMaxError = 0.0;  ///< Leave-one-out, metres.
  double looRmsRelative = 0.0, looMaxRelative = 0.0;
  double disparitySigma = 0.0;  ///< Disparity noise found by the fit, pixels.
  std::string loss;             ///< Robust loss used.
  std::string solver;           ///< Ceres' one-line summary.

  /// A few lines: model, RMS / max / leave-one-out errors (Ceres' BriefReport style).
  [[nodiscard]] std::string briefReport() const;
};

/// A model and its report.
struct RangeFit {
  RangeModel model;
  RangeFitReport report;
};

/// Smallest number of usable targets for \p kind: parameters + 1 (so that the residuals say
/// something): 3 for inverse, 6 finite-range targets for poly4.
int minimumTargets(RangeModelKind kind);

/// Checks a target list for the errors a calibration must not go on with, throwing
/// vsr::InvalidArgument with a message naming the targets: non-finite or non-positive
/// distance, non-finite disparity, duplicate names, duplicate (finite) distances, disparities
/// that do not decrease strictly with distance.
void checkSamples(const std::vector<RangeSample>& samples, const RangeFitOptions& options = {});

/// Fits \p kind to \p samples (checked with checkSamples()).
/// \throws vsr::InvalidArgument for too few targets, bad samples, or a fit that is not monotonic
///         over the calibrated disparities (e.g. poly4 wiggling between targets).
RangeFit fitRangeModel(RangeModelKind kind, const std::vector<RangeSample>& samples,
                       const RangeFitOptions& options = {});

}  // namespace vsr
