// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/range_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/numbers.h"

namespace vsr {
namespace {}  // namespace

std::string rangeModelName(RangeModelKind kind) {
  return kind == RangeModelKind::kInverse ? "inverse" : "poly4";
}

RangeModelKind parseRangeModelKind(const std::string& name) {
  if (name == "inverse") return RangeModelKind::kInverse;
  if (name == "poly4") return RangeModelKind::kPoly4;
  throw InvalidArgument("unknown range model '" + name + "' (expected inverse or poly4)");
}

std::string rangeStatusName(RangeStatus s) {
  switch (s) {
    case RangeStatus::kOk: return "ok";
    case RangeStatus::kExtrapolated: return "extrapolated";
    case RangeStatus::kOutOfRange: return "out-of-range";
    case RangeStatus::kBeyondInfinity: return "beyond-infinity";
    case RangeStatus::kInvalidInput: return "invalid-input";
  }
  return "unknown";
}

RangeModel::RangeModel(RangeModelKind kind, std::vector<double> params, Eigen::MatrixXd covariance,
                       double disparitySigma, double calibratedMin, double calibratedMax,
                       double centre, double scale, double extrapolationMargin)
    : kind_(kind),
      params_(std::move(params)),
      covariance_(std::move(covariance)),
      disparitySigma_(disparitySigma),
      dMin_(calibratedMin),
      dMax_(calibratedMax),
      centre_(centre),
      scale_(scale),
      margin_(extrapolationMargin) {
  const std::string name = rangeModelName(kind_);
  const std::size_t n = kind_ == RangeModelKind::kInverse ? 2 : 5;
  if (params_.size() != n) {
    throw InvalidArgument(name + " range model needs " + std::to_string(n) + " parameters, got " +
                          std::to_string(params_.size()));
  }
  for (double p : params_) {
    if (!std::isfinite(p)) throw InvalidArgument(name + " range model: a parameter is not finite");
  }
  if (covariance_.rows() != static_cast<Eigen::Index>(n) ||
      covariance_.cols() != static_cast<Eigen::Index>(n) || !covariance_.allFinite()) {
    throw InvalidArgument(name + " range model: covariance must be a finite " + std::to_string(n) +
                          "x" + std::to_string(n) + " matrix");
  }
  if (!std::isfinite(disparitySigma_) || disparitySigma_ < 0.0) {
    throw InvalidArgument(name + " range model: disparity sigma " + formatNumber(disparitySigma_) +
                          " must be finite and >= 0");
  }
  if (!std::isfinite(dMin_) || !std::isfinite(dMax_) || dMax_ <= dMin_) {
    throw InvalidArgument(name + " range model: calibrated disparity range [" +
                          formatNumber(dMin_) + ", " + formatNumber(dMax_) +
                          "] is empty or not finite");
  }
  if (!std::isfinite(margin_) || margin_ < 0.0 || margin_ > 10.0) {
    throw InvalidArgument(name + " range model: extrapolation margin " + formatNumber(margin_) +
                          " must be in [0, 10] (fraction of the calibrated span)");
  }
  if (kind_ == RangeModelKind::kPoly4 &&
      (!std::isfinite(scale_) || scale_ <= 0.0 || !std::isfinite(centre_))) {
    throw InvalidArgument("poly4 range model: normalisation centre " + formatNumber(centre_) +
                          " / scale " + formatNumber(scale_) + " must be finite with scale > 0");
  }
  if (kind_ == RangeModelKind::kInverse) {
    if (params_[0] <= 0.0) {
      throw InvalidArgument("inverse range model: a = " + formatNumber(params_[0]) +
                            " must be > 0 (range must fall as disparity grows)");
    }
    if (params_[1] >= dMax_) {
      throw InvalidArgument("inverse range model: pole d0 = " + formatNumber(params_[1]) +
                            " px is not below the largest calibrated disparity " +
                            formatNumber(dMax_));
    }
    return;
  }
  // poly4: strictly decreasing and positive over the calibrated range (estimate() checks the
  // slope again in the extrapolation margin).
  const double lo = dMin_;
  const double hi = dMax_;
  constexpr int kSamples = 400;
  for (int i = 0; i <= kSamples; ++i) {
    const double d = lo + (hi - lo) * i / kSamples;
    if (!(slopeAt(d) < 0.0) || !(rangeAt(d) > 0.0)) {
      throw InvalidArgument("poly4 range model is not monotonic over the calibrated disparities " +
                            formatNumber(lo) + ".." + formatNumber(hi) +
                            " px: at d = " + formatNumber(d) + " px range " +
                            formatNumber(rangeAt(d)) + " m, slope " + formatNumber(slopeAt(d)) +
                            " m/px (range must fall as disparity grows)");
    }
  }
}

double RangeModel::acceptedMin() const {
  const double lo = dMin_ - margin_ * (dMax_ - dMin_);
  return kind_ == RangeModelKind::kInverse ? std::max(lo, params_[1]) : lo;
}

double RangeModel::acceptedMax() const {
  return dMax_ + margin_ * (dMax_ - dMin_);
}

double RangeModel::rangeAt(double d) const {
  if (empty()) return kNaN;
  if (kind_ == RangeModelKind::kInverse) {
    const double den = d - params_[1];
    return den == 0.0 ? kNaN : params_[0] / den;
  }
  const double t = (d - centre_) / scale_;
  double z = 0.0;
  for (int k = 4; k >= 0; --k) z = z * t + params_[static_cast<std::size_t>(k)];
  return z;
}

double RangeModel::slopeAt(double d) const {
  if (empty()) return kNaN;
  if (kind_ == RangeModelKind::kInverse) {
    const double den = d - params_[1];
    return -params_[0] / (den * den);
  }
  const double t = (d - centre_) / scale_;
  double s = 0.0;
  for (int k = 4; k >= 1; --k) s = s * t + k * params_[static_cast<std::size_t>(k)];
  return s / scale_;
}

Eigen::VectorXd RangeModel::gradientAt(double d) const {
  if (kind_ == RangeModelKind::kInverse) {
    const double den = d - params_[1];
    Eigen::VectorXd g(2);
    g << 1.0 / den, params_[0] / (den * den);
    return g;
  }
  const double t = (d - centre_) / scale_;
  Eigen::VectorXd g(5);
  double p = 1.0;
  for (int k = 0; k < 5; ++k, p *= t) g(k) = p;
  return g;
}

double RangeModel::disparityAt(double range) const {
  if (empty() || std::isnan(range) || range <= 0.0) return kNaN;
  if (kind_ == RangeModelKind::kInverse) {
    return std::isinf(range) ? params_[1] : params_[0] / range + params_[1];
  }
  double lo = acceptedMin();
  double hi = acceptedMax();
  if (!(range <= rangeAt(lo) && range >= rangeAt(hi))) return kNaN;
  for (int i = 0; i < 100; ++i) {  // range decreases with d
    const double mid = 0.5 * (lo + hi);
    (rangeAt(mid) > range ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

RangeEstimate RangeModel::estimate(double d) const {
  RangeEstimate e;
  e.range = kNaN;
  e.sigma = kNaN;
  if (empty()) {
    e.reason = "no range model";
    return e;
  }
  if (!std::isfinite(d)) {
    e.reason = "disparity is not finite";
    return e;
  }
  if (kind_ == RangeModelKind::kInverse && d <= params_[1]) {
    e.status = RangeStatus::kBeyondInfinity;
    e.reason = "disparity " + formatNumber(d) +
               " px is not above the disparity at infinity d0 = " + formatNumber(params_[1]) +
               " px";
    return e;
  }
  if (d < acceptedMin() || d > acceptedMax()) {
    e.status = RangeStatus::kOutOfRange;
    e.reason = "disparity " + formatNumber(d) + " px is far outside the calibrated range " +
               formatNumber(dMin_) + ".." + formatNumber(dMax_) + " px (extrapolation allowed to " +
               formatNumber(acceptedMin()) + ".." + formatNumber(acceptedMax()) + ")";
    return e;
  }
  if (kind_ == RangeModelKind::kPoly4 && (!(slopeAt(d) < 0.0) || !(rangeAt(d) > 0.0))) {
    e.status = RangeStatus::kOutOfRange;
    e.reason = "disparity " + formatNumber(d) + " px is outside the calibrated range " +
               formatNumber(dMin_) + ".." + formatNumber(dMax_) +
               " px where the polynomial is no longer monotonic";
    return e;
  }
  e.range = rangeAt(d);
  const Eigen::VectorXd g = gradientAt(d);
  const double slope = slopeAt(d);
  const double var = slope * slope * disparitySigma_ * disparitySigma_ + g.dot(covariance_ * g);
  e.sigma = std::sqrt(std::max(0.0, var));
  e.valid = true;
  if (d < dMin_ || d > dMax_) {
    e.status = RangeStatus::kExtrapolated;
    e.extrapolated = true;
    e.reason = "disparity " + formatNumber(d) + " px is outside the calibrated range " +
               formatNumber(dMin_) + ".." + formatNumber(dMax_) + " px (extrapolated)";
  } else {
    e.status = RangeStatus::kOk;
  }
  return e;
}

std::string RangeModel::formula() const {
  if (empty()) return "(no model)";
  if (kind_ == RangeModelKind::kInverse) {
    const double d0 = params_[1];
    return "inverse: Z = " + formatNumber(params_[0]) + " / (d " + (d0 < 0.0 ? "+ " : "- ") +
           formatNumber(std::abs(d0)) + ")";
  }
  std::string s = "poly4: Z = ";
  for (int k = 0; k < 5; ++k) {
    const double c = params_[static_cast<std::size_t>(k)];
    s += (k == 0 ? formatNumber(c) : (c < 0.0 ? " - " : " + ") + formatNumber(std::abs(c))) +
         (k == 0 ? "" : (k == 1 ? " t" : " t^" + std::to_string(k)));
  }
  return s + ", t = (d " + (centre_ < 0.0 ? "+ " : "- ") + formatNumber(std::abs(centre_)) +
         ") / " + formatNumber(scale_);
}

}  // namespace vsr
