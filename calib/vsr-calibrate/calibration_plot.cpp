// SPDX-License-Identifier: GPL-2.0-or-later
#include "calibration_plot.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "vsrover/report/csv_writer.h"
#include "vsrover/report/figure.h"

namespace vsr::calib {

void saveCalibrationPlot(const CalibrationResult& result, const std::filesystem::path& png) {
  report::Figure fig(2, 2,
                     "Stereo range calibration (" + result.calibration.settings.describe() + ")");

  // Measured targets (finite ones; the distant target appears as the d0 line).
  std::vector<double> z;
  std::vector<double> d;
  double dMin = 1e300;
  double dMax = -1e300;
  double zMax = 0.0;
  double dDistant = NAN;
  for (const TargetMeasurement& t : result.targets) {
    if (t.distant) {
      dDistant = t.measurement.disparity;
      continue;
    }
    z.push_back(t.distance);
    d.push_back(t.measurement.disparity);
    dMin = std::min(dMin, t.measurement.disparity);
    dMax = std::max(dMax, t.measurement.disparity);
    zMax = std::max(zMax, t.distance);
  }

  report::Plot& curves = fig.at(0, 0);
  curves.title("disparity vs distance (paper Fig. 4)")
      .xlabel("distance [m]")
      .ylabel("disparity [full-resolution px]");
  for (const RangeFit& f : result.fits) {
    // Curve sampled over the calibrated disparities (and the inverse model out to 1.5 x range).
    std::vector<double> cz;
    std::vector<double> cd;
    const double lo = f.model.kind() == RangeModelKind::kInverse ? f.model.disparityAt(1.5 * zMax)
                                                                 : f.model.calibratedMin();
    const double hi = f.model.calibratedMax();
    for (int i = 0; i <= 200; ++i) {
      const double di = lo + (hi - lo) * i / 200.0;
      cz.push_back(f.model.rangeAt(di));
      cd.push_back(di);
    }
    curves.line(rangeModelName(f.model.kind()) + " fit", cz, cd);
  }
  curves.points("targets", z, d);
  if (std::isfinite(dDistant)) curves.hline(dDistant, "distant target");

  report::Plot& res = fig.at(0, 1);
  res.title("range residual").xlabel("distance [m]").ylabel("fitted - measured [%]");
  for (const RangeFit& f : result.fits) {
    std::vector<double> rz;
    std::vector<double> rr;
    std::vector<double> lz;
    std::vector<double> lr;
    for (const SampleFit& s : f.report.samples) {
      if (s.distant) continue;
      rz.push_back(s.distance);
      rr.push_back(100.0 * s.relativeError);
      if (std::isfinite(s.looRelativeError)) {
        lz.push_back(s.distance);
        lr.push_back(100.0 * s.looRelativeError);
      }
    }
    const std::string n = rangeModelName(f.model.kind());
    res.linePoints(n + " fit", rz, rr);
    res.points(n + " leave-one-out", lz, lr);
  }
  res.hline(0.0);
  if (zMax > 0.0) res.xrange(0.0, 1.08 * zMax);  // the farthest target clear of the frame

  report::Plot& roll = fig.at(1, 0);
  roll.title("roll search on distant targets")
      .xlabel("roll of right image [deg]")
      .ylabel("mean score");
  if (!result.roll.curve.empty()) {
    std::vector<double> a;
    std::vector<double> s;
    for (const RollSample& r : result.roll.curve) {
      a.push_back(r.deg);
      s.push_back(r.score);
    }
    roll.linePoints("score", a, s);
    roll.vline(result.roll.deg, "estimate");
  }

  report::Plot& sig = fig.at(1, 1);
  sig.title("range uncertainty (1 sigma)").xlabel("range [m]").ylabel("sigma [m]");
  for (const RangeFit& f : result.fits) {
    std::vector<double> sz;
    std::vector<double> ss;
    const double lo = std::max(f.model.acceptedMin(), f.model.calibratedMin());
    const double hi = f.model.calibratedMax();
    for (int i = 0; i <= 100; ++i) {
      const RangeEstimate e = f.model.estimate(lo + (hi - lo) * i / 100.0);
      if (!e.valid || e.range > 1.5 * zMax) continue;
      sz.push_back(e.range);
      ss.push_back(e.sigma);
    }
    sig.line(rangeModelName(f.model.kind()), sz, ss);
  }
  fig.save(png, Size{760, 480});
}

void saveCalibrationCsv(const CalibrationResult& result, const std::filesystem::path& csv) {
  std::vector<std::string> header{"name",        "distance_m", "disparity_px",
                                  "vertical_px", "score",      "margin"};
  for (const RangeFit& f : result.fits) {
    const std::string n = rangeModelName(f.model.kind());
    header.push_back(n + "_range_m");
    header.push_back(n + "_error_m");
    header.push_back(n + "_loo_error_m");
  }
  report::CsvWriter w(csv, header);
  for (const TargetMeasurement& t : result.targets) {
    std::vector<report::CsvCell> row{t.name,
                                     t.distance,
                                     t.measurement.disparity,
                                     t.measurement.verticalOffset,
                                     t.measurement.score,
                                     t.measurement.margin};
    for (const RangeFit& f : result.fits) {
      const auto it = std::find_if(f.report.samples.begin(), f.report.samples.end(),
                                   [&](const SampleFit& s) { return s.name == t.name; });
      const bool has = it != f.report.samples.end() && !t.distant;
      row.emplace_back(has ? it->fittedRange : NAN);
      row.emplace_back(has ? it->rangeError : NAN);
      row.emplace_back(has ? it->looError : NAN);
    }
    w.writeRow(row);
  }
  w.close();
}

}  // namespace vsr::calib
