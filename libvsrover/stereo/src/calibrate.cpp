// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/imageio/image_file.h"

namespace vsr {
namespace {

// v with \p decimals decimals; signed adds a '+' to positive values.
// A relative error with its sign always shown (+0.25, -1.10), as printf's %+.*f.
std::string signedFixed(double v, int decimals) {
  const std::string t = formatFixed(v, decimals);
  return t.front() == '-' ? t : "+" + t;
}

std::string distText(double z) {
  return std::isinf(z) ? std::string("inf") : formatFixed(z, 3);
}

}  // namespace

void CalibrationOptions::validate() const {
  correlator.validate();
  fit.validate();
  roll.validate();
  if (models.empty()) throw InvalidArgument("calibration: no model to fit (models is empty)");
  std::set<RangeModelKind> seen(models.begin(), models.end());
  if (seen.size() != models.size()) throw InvalidArgument("calibration: a model is listed twice");
  if (!seen.count(preferred)) {
    throw InvalidArgument("calibration: preferred model '" + rangeModelName(preferred) +
                          "' is not among the models fitted");
  }
  if (recommendedTargets < 1) {
    throw InvalidArgument("calibration: recommendedTargets " + std::to_string(recommendedTargets) +
                          " must be >= 1");
  }
}

CalibrationResult calibrate(const CaptureSet& set, const CalibrationOptions& options,
                            const CalibrationProgress& progress) {
  options.validate();
  CalibrationResult result;
  const int total = static_cast<int>(set.targets.size()) + 2;
  int done = 0;
  const auto step = [&](const std::string& what) {
    if (progress) progress(done, total, what);
    ++done;
  };

  // Too few targets for any requested model: say so before reading images.
  const auto nTargets = static_cast<int>(set.targets.size());
  int finite = 0;
  for (const CaptureTarget& t : set.targets)
    finite += t.distance < options.fit.distantRange ? 1 : 0;
  for (RangeModelKind k : options.models) {
    const int have = k == RangeModelKind::kInverse ? nTargets : finite;
    if (have < minimumTargets(k)) {
      throw InvalidArgument(
          "too few targets for the " + rangeModelName(k) + " model: " + std::to_string(have) +
          (k == RangeModelKind::kPoly4 ? " finite-range" : "") + " targets in '" +
          set.manifest.string() + "', at least " + std::to_string(minimumTargets(k)) +
          " are needed (12 is the normal case)");
    }
  }
  if (nTargets < options.recommendedTargets) {
    result.warnings.push_back("only " + std::to_string(nTargets) + " targets (the procedure uses " +
                              std::to_string(options.recommendedTargets) +
                              "): the fit and its leave-one-out figures are less reliable");
  }

  // Images.
  struct Pair {
    GrayImage left;
    GrayImage right;
  };
  std::vector<Pair> pairs;
  for (const CaptureTarget& t : set.targets) {
    step("reading " + t.name);
    Pair p{imageio::readGrayImage(t.left), imageio::readGrayImage(t.right)};
    for (const auto* img : {&p.left, &p.right}) {
      if (img->size() != set.imageSize) {
        throw SizeError("target '" + t.name + "': image '" +
                        (img == &p.left ? t.left : t.right).string() + "' is " +
                        toString(img->size()) + " but the manifest says image_size " +
                        toString(set.imageSize));
      }
    }
    pairs.push_back(std::move(p));
  }

  // Target points (regions: the most textured patch).
  RangeCorrelatorOptions co = options.correlator;
  co.rollDeg = 0.0;
  std::vector<Point2d> points;
  for (std::size_t i = 0; i < set.targets.size(); ++i) {
    const CaptureTarget& t = set.targets[i];
    if (t.pixel) {
      points.push_back(*t.pixel);
      continue;
    }
    RangeCorrelator rc(co);
    rc.setImages(view(pairs[i].left), view(pairs[i].right));
    const std::optional<Point2d> p = rc.mostTexturedPoint(*t.region);
    if (!p) {
      throw InvalidArgument("target '" + t.name + "': no " + toString(co.templateSize) +
                            " template fits in region " + toString(*t.region));
    }
    points.push_back(*p);
  }

  // Roll from the distant targets.
  step("roll");
  std::vector<DistantView> distant;
  for (std::size_t i = 0; i < set.targets.size(); ++i) {
    if (set.targets[i].distance >= options.fit.distantRange) {
      distant.push_back(
          DistantView{set.targets[i].name, view(pairs[i].left), view(pairs[i].right), points[i]});
    }
  }
  if (!options.roll.estimate) {
    result.roll.deg = options.roll.fixedDeg;
    result.roll.note = "fixed by the options";
  } else if (distant.empty()) {
    result.roll.deg = options.roll.fixedDeg;
    result.roll.note = "no distant target (>= " + formatFixed(options.fit.distantRange, 0) + " m)";
    result.warnings.push_back("no distant target: the roll is not estimated (" +
                              formatFixed(options.roll.fixedDeg, 2) + " deg used)");
  } else {
    result.roll = estimateRoll(distant, co, options.roll);
  }
  co.rollDeg = result.roll.deg;
  if (result.roll.estimated &&
      std::abs(result.roll.deg) >= options.roll.rangeDeg - options.roll.stepDeg - 1e-9) {
    result.warnings.push_back("roll estimate " + formatFixed(result.roll.deg, 3) +
                              " deg is at the end of the searched +-" +
                              formatFixed(options.roll.rangeDeg, 2) +
                              " deg: widen the roll search range (--roll-range)");
  }

  // Disparities with the roll taken out.
  step("disparities");
  RangeCorrelator rc(co);
  std::vector<RangeSample> samples;
  for (std::size_t i = 0; i < set.targets.size(); ++i) {
    const CaptureTarget& t = set.targets[i];
    TargetMeasurement tm;
    tm.name = t.name;
    tm.distance = t.distance;
    tm.distant = t.distance >= options.fit.distantRange;
    tm.pixel = points[i];
    tm.fromRegion = t.region.has_value();
    tm.measurement = rc.measure(view(pairs[i].left), view(pairs[i].right), points[i]);
    if (!tm.measurement.valid) {
      throw InvalidArgument("target '" + t.name + "' (" + t.left.filename().string() + " at (" +
                            formatFixed(points[i].x, 1) + ", " + formatFixed(points[i].y, 1) +
                            ")): no valid disparity: " + tm.measurement.reason);
    }
    if (tm.measurement.margin < 2.5 * co.minMargin) {
      result.warnings.push_back("target '" + t.name + "': small margin " +
                                formatFixed(tm.measurement.margin, 3) +
                                " to a second peak along the band (repetitive texture?): check "
                                "its residual, or move the target point");
    }
    samples.push_back(RangeSample{t.name, tm.measurement.disparity, t.distance});
    result.targets.push_back(tm);
  }
  checkSamples(samples, options.fit);

  for (RangeModelKind k : options.models)
    result.fits.push_back(fitRangeModel(k, samples, options.fit));

  StereoCalibration& cal = result.calibration;
  cal.settings = CalibrationSettings::of(co, set.imageSize);
  cal.rollDeg = result.roll.deg;
  cal.preferred = options.preferred;
  cal.minDisparity = co.minDisparity;
  cal.maxDisparity = co.maxDisparity;
  cal.verticalTolerance = co.verticalTolerance;
  cal.captureSet = set.manifest.string();
  for (const RangeFit& f : result.fits) {
    (f.model.kind() == RangeModelKind::kInverse ? cal.inverse : cal.poly4) = f.model;
  }
  cal.reportYaml = result.reportYaml();
  if (progress) progress(total, total, "done");
  return result;
}

std::string CalibrationResult::briefReport() const {
  std::string s = roll.briefReport() + "\n";
  for (const RangeFit& f : fits) s += f.report.briefReport() + "\n  " + f.model.formula() + "\n";
  return s;
}

std::string CalibrationResult::fullReport() const {
  std::ostringstream o;
  o << "Settings: " << calibration.settings.describe() << "\n";
  o << roll.briefReport() << "\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-10s %9s %11s %7s %7s", "target", "dist_m", "disp_px", "score",
                "margin");
  o << line;
  for (const RangeFit& f : fits) {
    const std::string n = rangeModelName(f.model.kind());
    std::snprintf(line, sizeof line, " %11s %9s %8s %9s", (n + "_m").c_str(), "resid_m", "resid%",
                  "loo%");
    o << line;
  }
  o << "\n";
  for (const TargetMeasurement& t : targets) {
    std::snprintf(line, sizeof line, "%-10s %9s %11.3f %7.3f %7.3f", t.name.c_str(),
                  distText(t.distance).c_str(), t.measurement.disparity, t.measurement.score,
                  t.measurement.margin);
    o << line;
    for (const RangeFit& f : fits) {
      const auto it = std::find_if(f.report.samples.begin(), f.report.samples.end(),
                                   [&](const SampleFit& s) { return s.name == t.name; });
      if (it == f.report.samples.end() || t.distant) {
        std::snprintf(line, sizeof line, " %11s %9s %8s %9s", "-", "-", "-", "-");
      } else {
        std::snprintf(line, sizeof line, " %11.3f %+9.3f %+8.2f %9s", it->fittedRange,
                      it->rangeError, 100.0 * it->relativeError,
                      std::isnan(it->looRelativeError)
                          ? "-"
                          : signedFixed(100.0 * it->looRelativeError, 2).c_str());
      }
      o << line;
    }
    o << "\n";
  }
  o << "\n";
  for (const RangeFit& f : fits) o << f.report.briefReport() << "\n  " << f.model.formula() << "\n";
  for (const std::string& w : warnings) o << "warning: " << w << "\n";
  return o.str();
}

std::string CalibrationResult::reportYaml() const {
  YAML::Emitter out;
  out.SetDoublePrecision(8);
  out << YAML::BeginMap;
  out << YAML::Key << "roll" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "deg" << YAML::Value << roll.deg;
  out << YAML::Key << "estimated" << YAML::Value << roll.estimated;
  out << YAML::Key << "targets" << YAML::Value << YAML::Flow << roll.targets;
  out << YAML::Key << "best_score" << YAML::Value << roll.bestScore;
  out << YAML::Key << "score_at_zero" << YAML::Value << roll.zeroScore;
  if (!roll.note.empty()) out << YAML::Key << "note" << YAML::Value << roll.note;
  out << YAML::EndMap;
  out << YAML::Key << "targets" << YAML::Value << YAML::BeginSeq;
  for (const TargetMeasurement& t : targets) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << t.name;
    out << YAML::Key << "distance_m" << YAML::Value;
    if (std::isinf(t.distance)) {
      out << ".inf";
    } else {
      out << t.distance;
    }
    out << YAML::Key << "pixel" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.pixel.x
        << t.pixel.y << YAML::EndSeq;
    out << YAML::Key << "disparity_px" << YAML::Value << t.measurement.disparity;
    out << YAML::Key << "vertical_px" << YAML::Value << t.measurement.verticalOffset;
    out << YAML::Key << "score" << YAML::Value << t.measurement.score;
    out << YAML::Key << "margin" << YAML::Value << t.measurement.margin;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "models" << YAML::Value << YAML::BeginMap;
  for (const RangeFit& f : fits) {
    const RangeFitReport& r = f.report;
    out << YAML::Key << rangeModelName(r.kind) << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "targets_used" << YAML::Value << r.used;
    out << YAML::Key << "loss" << YAML::Value << r.loss;
    out << YAML::Key << "rms_error_m" << YAML::Value << r.rmsError;
    out << YAML::Key << "max_error_m" << YAML::Value << r.maxError;
    out << YAML::Key << "rms_relative" << YAML::Value << r.rmsRelative;
    out << YAML::Key << "max_relative" << YAML::Value << r.maxRelative;
    out << YAML::Key << "loo_targets" << YAML::Value << r.looCount;
    out << YAML::Key << "loo_rms_error_m" << YAML::Value << r.looRmsError;
    out << YAML::Key << "loo_max_error_m" << YAML::Value << r.looMaxError;
    out << YAML::Key << "loo_rms_relative" << YAML::Value << r.looRmsRelative;
    out << YAML::Key << "loo_max_relative" << YAML::Value << r.looMaxRelative;
    out << YAML::Key << "disparity_sigma_px" << YAML::Value << r.disparitySigma;
    out << YAML::Key << "residuals" << YAML::Value << YAML::BeginSeq;
    for (const SampleFit& s : r.samples) {
      if (s.distant) continue;
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name
          << YAML::Key << "fitted_m" << YAML::Value << s.fittedRange << YAML::Key << "error_m"
          << YAML::Value << s.rangeError << YAML::Key << "loo_error_m" << YAML::Value
          << (std::isnan(s.looError) ? 0.0 : s.looError) << YAML::EndMap;
    }
    out << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return out.c_str();
}

}  // namespace vsr
