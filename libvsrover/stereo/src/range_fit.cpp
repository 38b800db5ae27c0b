// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/range_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <string>

#include <Eigen/Dense>
#include <ceres/ceres.h>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/numbers.h"

namespace vsr {
namespace {

std::string dist(double z) {
  return std::isinf(z) ? std::string("infinity") : formatNumber(z) + " m";
}

struct InverseResidual {
  double d;
  double invZ;
  template <class T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(d) - (p[0] * T(invZ) + p[1]);
    return true;
  }
};

struct Poly4Residual {
  double t;
  double z;
  template <class T>
  bool operator()(const T* c, T* r) const {
    T v = c[4];
    for (int k = 3; k >= 0; --k) v = v * T(t) + c[k];
    r[0] = (v - T(z)) / T(z);
    return true;
  }
};

// Penalty on a rising poly4 at normalised disparity t: w * max(0, dZ/dt + slack).
struct SlopePenalty {
  double t;
  double weight;
  double slack;
  template <class T>
  bool operator()(const T* c, T* r) const {
    T s = T(4.0) * c[4];
    for (int k = 3; k >= 1; --k) s = s * T(t) + T(static_cast<double>(k)) * c[k];
    const T v = s + T(slack);
    r[0] = v > T(0.0) ? T(weight) * v : T(0.0);
    return true;
  }
};

// The samples a model uses, with the quantities its residuals need.
struct Prepared {
  std::vector<double> d;
  std::vector<double> z;           // inf allowed for inverse
  std::vector<std::size_t> index;  // into the sorted sample list
};

double polyAt(const std::vector<double>& c, double t) {
  double v = 0.0;
  for (int k = 4; k >= 0; --k) v = v * t + c[static_cast<std::size_t>(k)];
  return v;
}

struct Solution {
  std::vector<double> params;
  Eigen::MatrixXd covariance;  // unscaled (J^T J)^-1, empty when not asked for
  std::string summary;
};

// Linear least squares start, then Ceres (with the robust loss) and, optionally, the covariance.
Solution solve(RangeModelKind kind, const Prepared& p, double centre, double scale,
               const RangeFitOptions& o, bool covariance) {
  const bool inverse = kind == RangeModelKind::kInverse;
  const int n = static_cast<int>(p.d.size());
  const int np = inverse ? 2 : 5;
  Eigen::MatrixXd A(n, np);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    if (inverse) {
      A(i, 0) = std::isinf(p.z[ii]) ? 0.0 : 1.0 / p.z[ii];
      A(i, 1) = 1.0;
      b(i) = p.d[ii];
    } else {
      const double t = (p.d[ii] - centre) / scale;
      double tk = 1.0;
      for (int k = 0; k < 5; ++k, tk *= t) A(i, k) = tk / p.z[ii];
      b(i) = 1.0;
    }
  }
  const Eigen::VectorXd x0 = A.colPivHouseholderQr().solve(b);
  Solution s;
  s.params.assign(x0.data(), x0.data() + np);

  ceres::Problem problem;
  const double scaleDefault = inverse ? 0.5 : 0.02;
  const double ls = o.lossScale > 0.0 ? o.lossScale : scaleDefault;
  ceres::LossFunction* loss = nullptr;
  if (o.loss == RobustLoss::kHuber) loss = new ceres::HuberLoss(ls);
  if (o.loss == RobustLoss::kCauchy) loss = new ceres::CauchyLoss(ls);
  for (int i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    if (inverse) {
      const double invZ = std::isinf(p.z[ii]) ? 0.0 : 1.0 / p.z[ii];
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<InverseResidual, 1, 2>(
                                   new InverseResidual{p.d[ii], invZ}),
                               loss, s.params.data());
    } else {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Poly4Residual, 1, 5>(
                                   new Poly4Residual{(p.d[ii] - centre) / scale, p.z[ii]}),
                               loss, s.params.data());
    }
  }
  if (!inverse && o.constrainMonotonic) {
    // Sample the calibrated range (t in [-1, 1]).
    constexpr int kPoints = 64;
    const double lim = 1.0;
    for (int k = 0; k <= kPoints; ++k) {
      const double t = -lim + 2.0 * lim * k / kPoints;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<SlopePenalty, 1, 5>(new SlopePenalty{t, 100.0, 1e-3}),
          nullptr, s.params.data());
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw InvalidArgument(rangeModelName(kind) + " range fit failed: " + summary.message);
  }
  s.summary = summary.BriefReport();
  if (covariance) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> blocks{{s.params.data(), s.params.data()}};
    if (!cov.Compute(blocks, &problem)) {
      throw InvalidArgument(rangeModelName(kind) +
                            " range fit is degenerate: the targets do not determine its " +
                            std::to_string(np) + " parameters");
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(np, np);
    cov.GetCovarianceBlock(s.params.data(), s.params.data(), c.data());
    s.covariance = c;
  }
  return s;
}

double evalRange(RangeModelKind kind, const std::vector<double>& params, double centre,
                 double scale, double d) {
  if (kind == RangeModelKind::kInverse) {
    const double den = d - params[1];
    return den == 0.0 ? kNaN : params[0] / den;
  }
  return polyAt(params, (d - centre) / scale);
}

}  // namespace

std::string robustLossName(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone: return "none";
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
  }
  return "unknown";
}

RobustLoss parseRobustLoss(const std::string& name) {
  for (auto l : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (name == robustLossName(l)) return l;
  }
  throw InvalidArgument("unknown robust loss '" + name + "' (expected none, huber or cauchy)");
}

void RangeFitOptions::validate() const {
  if (!std::isfinite(lossScale) || lossScale < 0.0) {
    throw InvalidArgument("range fit: lossScale " + formatNumber(lossScale) +
                          " must be finite and >= 0");
  }
  if (!std::isfinite(extrapolationMargin) || extrapolationMargin < 0.0 ||
      extrapolationMargin > 10.0) {
    throw InvalidArgument("range fit: extrapolationMargin " + formatNumber(extrapolationMargin) +
                          " must be in [0, 10]");
  }
  if (!std::isfinite(distantRange) || distantRange <= 0.0) {
    throw InvalidArgument("range fit: distantRange " + formatNumber(distantRange) +
                          " must be > 0 m");
  }
}

int minimumTargets(RangeModelKind kind) {
  return kind == RangeModelKind::kInverse ? 3 : 6;
}

void checkSamples(const std::vector<RangeSample>& samples, const RangeFitOptions& options) {
  options.validate();
  std::set<std::string> names;
  for (const RangeSample& s : samples) {
    if (std::isnan(s.distance) || s.distance <= 0.0) {
      throw InvalidArgument("target '" + s.name + "': distance " + formatNumber(s.distance) +
                            " must be a positive number of metres (or infinity)");
    }
    if (!std::isfinite(s.disparity)) {
      throw InvalidArgument("target '" + s.name + "': disparity " + formatNumber(s.disparity) +
                            " is not finite");
    }
    if (!names.insert(s.name).second) {
      throw InvalidArgument("target name '" + s.name + "' appears twice");
    }
  }
  std::vector<RangeSample> sorted = samples;
  std::stable_sort(sorted.begin(), sorted.end(), [](const RangeSample& a, const RangeSample& b) {
    return a.distance < b.distance;
  });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    const RangeSample& a = sorted[i - 1];
    const RangeSample& b = sorted[i];
    const bool bothDistant =
        a.distance >= options.distantRange && b.distance >= options.distantRange;
    const bool same = a.distance == b.distance ||
                      (std::isfinite(b.distance) &&
                       std::abs(a.distance - b.distance) <= 1e-9 * std::abs(b.distance));
    if (!bothDistant && same) {
      throw InvalidArgument("targets '" + a.name + "' and '" + b.name +
                            "' have the same distance " + dist(a.distance) +
                            " (duplicate distances)");
    }
    if (!bothDistant && !(b.disparity < a.disparity)) {
      throw InvalidArgument("disparity does not decrease with distance: target '" + b.name +
                            "' at " + dist(b.distance) + " has disparity " +
                            formatNumber(b.disparity) + " px, target '" + a.name + "' nearer at " +
                            dist(a.distance) + " has " + formatNumber(a.disparity) +
                            " px (a wrong distance, a swapped image pair or a false match)");
    }
  }
}

RangeFit fitRangeModel(RangeModelKind kind, const std::vector<RangeSample>& samples,
                       const RangeFitOptions& options) {
  checkSamples(samples, options);
  const bool inverse = kind == RangeModelKind::kInverse;
  const std::string name = rangeModelName(kind);
  std::vector<RangeSample> sorted = samples;
  std::stable_sort(sorted.begin(), sorted.end(), [](const RangeSample& a, const RangeSample& b) {
    return a.distance < b.distance;
  });
  Prepared p;
  int finite = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const bool distant = sorted[i].distance >= options.distantRange;
    if (!distant) ++finite;
    if (!inverse && distant) continue;
    p.d.push_back(sorted[i].disparity);
    p.z.push_back(sorted[i].distance);
    p.index.push_back(i);
  }
  const int need = minimumTargets(kind);
  if (static_cast<int>(p.d.size()) < need || (inverse && finite < 1)) {
    throw InvalidArgument(
        "too few targets for the " + name + " model: " + std::to_string(p.d.size()) +
        (inverse ? " targets" : " finite-range targets (distant ones do not count)") +
        ", at least " + std::to_string(need) +
        (inverse ? " (with at least one at a finite range)" : "") +
        " are needed (12 is the normal case)");
  }
  const auto [dLo, dHi] = std::minmax_element(p.d.begin(), p.d.end());
  const double centre = inverse ? 0.0 : 0.5 * (*dLo + *dHi);
  const double scale = inverse ? 1.0 : std::max(1e-9, 0.5 * (*dHi - *dLo));

  const Solution sol = solve(kind, p, centre, scale, options, true);
  const int n = static_cast<int>(p.d.size());
  const int np = inverse ? 2 : 5;

  // Residual variance (plain residuals) and disparity noise.
  double ssr = 0.0;
  double ssd = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    if (inverse) {
      const double r =
          p.d[ii] - (sol.params[0] * (std::isinf(p.z[ii]) ? 0.0 : 1.0 / p.z[ii]) + sol.params[1]);
      ssr += r * r;
      ssd += r * r;
    } else {
      const double zf = evalRange(kind, sol.params, centre, scale, p.d[ii]);
      const double r = (zf - p.z[ii]) / p.z[ii];
      ssr += r * r;
      // Slope of range over disparity from the neighbouring targets (not from the fitted
      // polynomial, which may be nearly flat at the short-range end).
      const std::size_t lo = ii == 0 ? 0 : ii - 1;
      const std::size_t hi = ii + 1 < p.d.size() ? ii + 1 : ii;
      const double slope = (p.z[hi] - p.z[lo]) / (p.d[hi] - p.d[lo]);
      const double rd = slope != 0.0 ? (zf - p.z[ii]) / slope : 0.0;
      ssd += rd * rd;
    }
  }
  const double dof = n - np;
  const double s2 = ssr / dof;
  const double dispSigma = std::sqrt(ssd / dof);

  // Monotonicity over the calibrated range (the constructor checks) and, for inverse, the pole
  // below every finite target.
  if (inverse) {
    double minFinite = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.d.size(); ++i) {
      if (!std::isinf(p.z[i]) && p.z[i] < options.distantRange)
        minFinite = std::min(minFinite, p.d[i]);
    }
    if (!(sol.params[0] > 0.0) || !(sol.params[1] < minFinite)) {
      throw InvalidArgument("inverse range fit is not monotonic over the calibrated range: a = " +
                            formatNumber(sol.params[0]) + ", d0 = " + formatNumber(sol.params[1]) +
                            " px (need a > 0 and d0 below the smallest finite-range disparity " +
                            formatNumber(minFinite) + " px)");
    }
  }
  RangeFit fit;
  fit.model = RangeModel(kind, sol.params, sol.covariance * s2, dispSigma, *dLo, *dHi, centre,
                         scale, options.extrapolationMargin);

  RangeFitReport& rep = fit.report;
  rep.kind = kind;
  rep.used = n;
  rep.disparitySigma = dispSigma;
  rep.loss = robustLossName(options.loss);
  rep.solver = sol.summary;
  double se = 0.0;
  double sr = 0.0;
  double le = 0.0;
  double lr = 0.0;
  int finiteUsed = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    SampleFit sf;
    sf.name = sorted[i].name;
    sf.distance = sorted[i].distance;
    sf.disparity = sorted[i].disparity;
    sf.distant = sorted[i].distance >= options.distantRange;
    sf.used = inverse || !sf.distant;
    sf.fittedRange = fit.model.rangeAt(sf.disparity);
    sf.looRange = kNaN;
    sf.looError = kNaN;
    sf.looRelativeError = kNaN;
    const double dModel = fit.model.disparityAt(sf.distance);
    sf.disparityResidual = std::isnan(dModel) ? kNaN : sf.disparity - dModel;
    if (sf.distant) {
      sf.rangeError = kNaN;
      sf.relativeError = kNaN;
      sf.looNote = "distant target";
    } else {
      sf.rangeError = sf.fittedRange - sf.distance;
      sf.relativeError = sf.rangeError / sf.distance;
      se += sf.rangeError * sf.rangeError;
      sr += sf.relativeError * sf.relativeError;
      rep.maxError = std::max(rep.maxError, std::abs(sf.rangeError));
      rep.maxRelative = std::max(rep.maxRelative, std::abs(sf.relativeError));
      ++finiteUsed;
      if (options.leaveOneOut) {
        Prepared q;
        for (std::size_t k = 0; k < p.d.size(); ++k) {
          if (p.index[k] == i) continue;
          q.d.push_back(p.d[k]);
          q.z.push_back(p.z[k]);
          q.index.push_back(p.index[k]);
        }
        int qFinite = 0;
        for (double z : q.z) qFinite += z < options.distantRange ? 1 : 0;
        if (static_cast<int>(q.d.size()) < np || qFinite < 1) {
          sf.looNote = "too few targets left";
        } else {
          try {
            const Solution ls = solve(kind, q, centre, scale, options, false);
            sf.looRange = evalRange(kind, ls.params, centre, scale, sf.disparity);
            sf.looError = sf.looRange - sf.distance;
            sf.looRelativeError = sf.looError / sf.distance;
            const auto [qLo, qHi] = std::minmax_element(q.d.begin(), q.d.end());
            sf.looExtrapolated = sf.disparity < *qLo || sf.disparity > *qHi;
            le += sf.looError * sf.looError;
            lr += sf.looRelativeError * sf.looRelativeError;
            rep.looMaxError = std::max(rep.looMaxError, std::abs(sf.looError));
            rep.looMaxRelative = std::max(rep.looMaxRelative, std::abs(sf.looRelativeError));
            ++rep.looCount;
          } catch (const InvalidArgument& e) {
            sf.looNote = e.what();
          }
        }
      }
    }
    rep.samples.push_back(sf);
  }
  if (finiteUsed > 0) {
    rep.rmsError = std::sqrt(se / finiteUsed);
    rep.rmsRelative = std::sqrt(sr / finiteUsed);
  }
  if (rep.looCount > 0) {
    rep.looRmsError = std::sqrt(le / rep.looCount);
    rep.looRmsRelative = std::sqrt(lr / rep.looCount);
  }
  return fit;
}

std::string RangeFitReport::briefReport() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %d targets, loss %s, disparity sigma %.3f px\n"
                "  fit error: RMS %.3f m (%.2f %%), max %.3f m (%.2f %%)\n"
                "  leave-one-out (%d targets): RMS %.3f m (%.2f %%), max %.3f m (%.2f %%)",
                rangeModelName(kind).c_str(), used, loss.c_str(), disparitySigma, rmsError,
                100.0 * rmsRelative, maxError, 100.0 * maxRelative, looCount, looRmsError,
                100.0 * looRmsRelative, looMaxError, 100.0 * looMaxRelative);
  return buf;
}

}  // namespace vsr
