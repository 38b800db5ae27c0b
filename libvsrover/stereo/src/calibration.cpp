// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/calibration.h"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/config/yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/report/files.h"

namespace vsr {
namespace {

std::string subsampleText(const std::optional<Size>& s) {
  return s ? toString(*s) : "none";
}

void emitSize(YAML::Emitter& out, Size s) {
  out << YAML::Flow << YAML::BeginSeq << s.width << s.height << YAML::EndSeq;
}

Size readSize(const config::Node& n) {
  const std::vector<int> v = n.as<std::vector<int>>();
  if (v.size() != 2 || v[0] <= 0 || v[1] <= 0)
    n.fail("must be [width, height] with positive values");
  return Size{v[0], v[1]};
}

void emitModel(YAML::Emitter& out, const RangeModel& m) {
  out << YAML::BeginMap;
  out << YAML::Key << "params" << YAML::Value << YAML::Flow << m.params();
  out << YAML::Key << "covariance" << YAML::Value << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < m.covariance().rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(m.covariance().cols()));
    for (Eigen::Index c = 0; c < m.covariance().cols(); ++c) {
      row[static_cast<std::size_t>(c)] = m.covariance()(r, c);
    }
    out << YAML::Flow << row;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "disparity_sigma_px" << YAML::Value << m.disparitySigma();
  out << YAML::Key << "calibrated_disparity_px" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << m.calibratedMin() << m.calibratedMax() << YAML::EndSeq;
  if (m.kind() == RangeModelKind::kPoly4) {
    out << YAML::Key << "normalisation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
        << "centre" << YAML::Value << m.centre() << YAML::Key << "scale" << YAML::Value << m.scale()
        << YAML::EndMap;
  }
  out << YAML::Key << "extrapolation_margin" << YAML::Value << m.extrapolationMargin();
  out << YAML::Key << "formula" << YAML::Value << m.formula();
  out << YAML::EndMap;
}

RangeModel readModel(const config::Node& n, RangeModelKind kind) {
  n.allowOnly({"params", "covariance", "disparity_sigma_px", "calibrated_disparity_px",
               "normalisation", "extrapolation_margin", "formula"});
  const std::vector<double> params = n.child("params").as<std::vector<double>>();
  const std::vector<config::Node> rows = n.child("covariance").elements();
  Eigen::MatrixXd cov(static_cast<Eigen::Index>(rows.size()),
                      static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<double> row = rows[r].as<std::vector<double>>();
    if (row.size() != rows.size())
      rows[r].fail("must have " + std::to_string(rows.size()) + " values");
    for (std::size_t c = 0; c < row.size(); ++c) {
      cov(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c];
    }
  }
  const double sigma = n.child("disparity_sigma_px").as<double>();
  const std::vector<double> range = n.child("calibrated_disparity_px").as<std::vector<double>>();
  if (range.size() != 2) n.child("calibrated_disparity_px").fail("must be [min, max]");
  double centre = 0.0;
  double scale = 1.0;
  if (kind == RangeModelKind::kPoly4) {
    const config::Node nn = n.child("normalisation");
    nn.allowOnly({"centre", "scale"});
    centre = nn.child("centre").as<double>();
    scale = nn.child("scale").as<double>();
  }
  const double margin = n.child("extrapolation_margin").as<double>();
  try {
    return RangeModel(kind, params, cov, sigma, range[0], range[1], centre, scale, margin);
  } catch (const InvalidArgument& e) {
    n.fail(std::string("is not a usable range model: ") + e.what());
  }
}

}  // namespace

CalibrationSettings CalibrationSettings::of(const RangeCorrelatorOptions& o, Size imageSize) {
  return CalibrationSettings{imageSize, o.frontEnd.subsample, o.frontEnd.dog, o.templateSize};
}

std::string CalibrationSettings::describe() const {
  return toString(imageSize) + " images, subsample " + subsampleText(subsample) + ", DoG " +
         std::to_string(dog.inner) + "/" + std::to_string(dog.outer) + ", template " +
         toString(templateSize);
}

const RangeModel& StereoCalibration::model(std::optional<RangeModelKind> kind) const {
  const RangeModelKind k = kind.value_or(preferred);
  const std::optional<RangeModel>& m = k == RangeModelKind::kInverse ? inverse : poly4;
  if (!m) {
    throw ConfigError((source.empty() ? std::string("calibration") : source) + " has no " +
                      rangeModelName(k) + " model");
  }
  return *m;
}

RangeEstimate StereoCalibration::range(double d, std::optional<RangeModelKind> kind) const {
  return model(kind).estimate(d);
}

void StereoCalibration::checkSettings(const CalibrationSettings& inUse) const {
  std::string diffs;
  const auto add = [&](const std::string& field, const std::string& file, const std::string& now) {
    diffs += (diffs.empty() ? "" : "; ") + field + " " + file + " in the calibration but " + now +
             " in use";
  };
  if (inUse.imageSize != settings.imageSize) {
    add("image size", toString(settings.imageSize), toString(inUse.imageSize));
  }
  if (inUse.subsample != settings.subsample) {
    add("subsample", subsampleText(settings.subsample), subsampleText(inUse.subsample));
  }
  if (!(inUse.dog == settings.dog)) {
    add("DoG windows",
        std::to_string(settings.dog.inner) + "/" + std::to_string(settings.dog.outer),
        std::to_string(inUse.dog.inner) + "/" + std::to_string(inUse.dog.outer));
  }
  if (inUse.templateSize != settings.templateSize) {
    add("template size", toString(settings.templateSize), toString(inUse.templateSize));
  }
  if (!diffs.empty()) {
    throw ConfigError((source.empty() ? std::string("calibration") : source) +
                      " was made under other settings than those in use (" + diffs +
                      "): recalibrate with these settings or use the calibration's");
  }
}

void StereoCalibration::apply(RangeCorrelatorOptions& o, Size imageSize) const {
  checkSettings(CalibrationSettings::of(o, imageSize));
  o.rollDeg = rollDeg;
}

std::string StereoCalibration::toYaml() const {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kCalibrationFormat;
  out << YAML::Key << "version" << YAML::Value << kCalibrationVersion;
  out << YAML::Key << "created_by" << YAML::Value << createdBy;
  out << YAML::Key << "capture_set" << YAML::Value << captureSet;
  out << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "image_size" << YAML::Value;
  emitSize(out, settings.imageSize);
  out << YAML::Key << "subsample" << YAML::Value;
  if (settings.subsample) {
    emitSize(out, *settings.subsample);
  } else {
    out << "none";
  }
  out << YAML::Key << "dog" << YAML::Value << YAML::Flow << YAML::BeginSeq << settings.dog.inner
      << settings.dog.outer << YAML::EndSeq;
  out << YAML::Key << "template" << YAML::Value;
  emitSize(out, settings.templateSize);
  out << YAML::Key << "search" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "min_disparity_px" << YAML::Value << minDisparity << YAML::Key << "max_disparity_px"
      << YAML::Value << maxDisparity << YAML::Key << "vertical_tolerance_px" << YAML::Value
      << verticalTolerance << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "roll_deg" << YAML::Value << rollDeg;
  out << YAML::Key << "preferred_model" << YAML::Value << rangeModelName(preferred);
  out << YAML::Key << "models" << YAML::Value << YAML::BeginMap;
  if (inverse) {
    out << YAML::Key << "inverse" << YAML::Value;
    emitModel(out, *inverse);
  }
  if (poly4) {
    out << YAML::Key << "poly4" << YAML::Value;
    emitModel(out, *poly4);
  }
  out << YAML::EndMap;
  if (!reportYaml.empty()) {
    out << YAML::Key << "report" << YAML::Value << YAML::Load(reportYaml);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void StereoCalibration::save(const std::filesystem::path& file) const {
  // Atomic (a temporary file renamed over the old one): a failed write leaves the old file.
  report::writeTextFile(file, "# vsrover stereo calibration (docs/calibration.md). Made by " +
                                  createdBy + ".\n" + toYaml());
}

StereoCalibration StereoCalibration::load(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f) throw IoError("cannot read calibration file '" + file.string() + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse(ss.str(), file.string());
}

StereoCalibration StereoCalibration::parse(const std::string& text, const std::string& source) {
  const config::Node root = config::parse(text, source);
  if (!root.isMap()) root.fail("must be a map (a stereo calibration)");
  root.allowOnly({"format", "version", "created_by", "capture_set", "settings", "roll_deg",
                  "preferred_model", "models", "report"});
  const config::Node fmt = root.child("format");
  if (fmt.as<std::string>() != kCalibrationFormat) {
    fmt.fail("must be '" + std::string(kCalibrationFormat) + "' (not a stereo calibration file?)");
  }
  const config::Node ver = root.child("version");
  const int version = ver.as<int>();
  if (version < 1 || version > kCalibrationVersion) {
    ver.fail("is " + std::to_string(version) + "; this build reads versions 1.." +
             std::to_string(kCalibrationVersion));
  }
  StereoCalibration cal;
  cal.source = source;
  root.read("created_by", cal.createdBy);
  root.read("capture_set", cal.captureSet);
  const config::Node s = root.child("settings");
  s.allowOnly({"image_size", "subsample", "dog", "template", "search"});
  cal.settings.imageSize = readSize(s.child("image_size"));
  const config::Node sub = s.child("subsample");
  if (sub.yaml().IsScalar() && sub.as<std::string>() == "none") {
    cal.settings.subsample = std::nullopt;
  } else {
    cal.settings.subsample = readSize(sub);
  }
  const std::vector<int> dog = s.child("dog").as<std::vector<int>>();
  if (dog.size() != 2) s.child("dog").fail("must be [inner, outer]");
  cal.settings.dog = DogOptions{dog[0], dog[1]};
  try {
    cal.settings.dog.validate();
  } catch (const InvalidArgument& e) {
    s.child("dog").fail(e.what());
  }
  cal.settings.templateSize = readSize(s.child("template"));
  if (s.has("search")) {
    const config::Node se = s.child("search");
    se.allowOnly({"min_disparity_px", "max_disparity_px", "vertical_tolerance_px"});
    se.read("min_disparity_px", cal.minDisparity);
    se.read("max_disparity_px", cal.maxDisparity);
    se.read("vertical_tolerance_px", cal.verticalTolerance);
  }
  cal.rollDeg = root.child("roll_deg").as<double>();
  const config::Node pref = root.child("preferred_model");
  try {
    cal.preferred = parseRangeModelKind(pref.as<std::string>());
  } catch (const InvalidArgument& e) {
    pref.fail(e.what());
  }
  const config::Node models = root.child("models");
  models.allowOnly({"inverse", "poly4"});
  if (models.has("inverse"))
    cal.inverse = readModel(models.child("inverse"), RangeModelKind::kInverse);
  if (models.has("poly4")) cal.poly4 = readModel(models.child("poly4"), RangeModelKind::kPoly4);
  if (!cal.inverse && !cal.poly4) models.fail("holds no model (inverse or poly4)");
  if ((cal.preferred == RangeModelKind::kInverse && !cal.inverse) ||
      (cal.preferred == RangeModelKind::kPoly4 && !cal.poly4)) {
    pref.fail("names a model that the file does not hold");
  }
  if (root.has("report")) cal.reportYaml = YAML::Dump(root.child("report").yaml());
  return cal;
}

}  // namespace vsr
