// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-range LEFT RIGHT X Y [--calib calib.yaml] [--subsample WxH|none] [--template WxH]
//           [--dog A,B] [--max-disparity N] [--min-disparity N] [--vertical-tolerance N]
//           [--model inverse|poly4] [--json]
//
// Measures the stereo disparity of the left-image point (X, Y) (full-resolution pixels): the
// template around it searched along the epipolar band of RIGHT. Prints the disparity in
// full-resolution pixels (sub-pixel), the score and validity and, with a calibration, the range
// and its sigma. The flags mean the same as in vsr-match. With --calib, settings not given on
// the command line are the calibration's; given ones must agree with it (a calibration made
// under other settings is refused). Exit status: 0 valid, 3 measured but not valid (the reason
// is printed), 1 error, 2 bad command line.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/stereo/calibration.h"
#include "vsrover/stereo/range_correlator.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/correlator_flags.h"

namespace vsr {
namespace {

constexpr int kExitInvalid = 3;

struct Args {
  std::string left;
  std::string right;
  double x = 0.0;
  double y = 0.0;
  std::string calib;
  app::FrontEndFlags frontEnd;
  app::DisparitySearchFlags search;
  std::string model;
  bool json = false;
  // Which settings were given on the command line.
  bool hasSubsample = false;
  bool hasTemplate = false;
  bool hasDog = false;
};

nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

int run(const Args& args) {
  const cv::Mat left = imageio::readGrayMat(args.left);
  const cv::Mat right = imageio::readGrayMat(args.right);
  if (left.size() != right.size()) {
    throw SizeError("LEFT " + args.left + " is " + std::to_string(left.cols) + "x" +
                    std::to_string(left.rows) + " but RIGHT " + args.right + " is " +
                    std::to_string(right.cols) + "x" + std::to_string(right.rows));
  }
  std::optional<StereoCalibration> cal;
  if (!args.calib.empty()) cal = StereoCalibration::load(args.calib);

  RangeCorrelatorOptions o;
  o.frontEnd.subsample = config::parseSubsample(args.frontEnd.subsample);
  o.templateSize = config::parseSize(args.frontEnd.templ);
  o.frontEnd.dog = config::parseDog(args.frontEnd.dog);
  if (cal) {  // settings not on the command line: the calibration's
    if (!args.hasSubsample) o.frontEnd.subsample = cal->settings.subsample;
    if (!args.hasTemplate) o.templateSize = cal->settings.templateSize;
    if (!args.hasDog) o.frontEnd.dog = cal->settings.dog;
  }
  o.maxDisparity = args.search.maxDisparity;
  o.minDisparity = args.search.minDisparity;
  o.verticalTolerance = args.search.verticalTolerance;
  const Size imageSize{left.cols, left.rows};
  if (cal) cal->apply(o, imageSize);  // refuses other settings, sets the roll
  std::optional<RangeModelKind> model;
  if (!args.model.empty()) model = parseRangeModelKind(args.model);

  RangeCorrelator rc(o);
  const DisparityMeasurement m = rc.measure(view(left), view(right), Point2d{args.x, args.y});
  std::optional<RangeEstimate> range;
  std::string modelName;
  if (cal && m.valid) {
    range = cal->range(m.disparity, model);
    modelName = rangeModelName(model.value_or(cal->preferred));
  }
  const bool ok = m.valid && (!cal || (range && range->valid));

  if (args.json) {
    nlohmann::json j;
    j["disparity_px"] = finiteOrNull(m.disparity);
    j["vertical_px"] = finiteOrNull(m.verticalOffset);
    j["left"] = {m.left.x, m.left.y};
    j["right"] = {finiteOrNull(m.right.x), finiteOrNull(m.right.y)};
    j["score"] = m.score;
    j["margin"] = m.margin;
    j["ratio"] = m.ratio;
    j["valid"] = m.valid;
    j["status"] = disparityStatusName(m.status);
    j["reason"] = m.reason;
    j["settings"] = CalibrationSettings::of(o, imageSize).describe();
    j["roll_deg"] = o.rollDeg;
    if (cal) {
      j["calibration"] = args.calib;
      j["model"] = modelName.empty() ? nlohmann::json() : nlohmann::json(modelName);
      if (range) {
        j["range_m"] = finiteOrNull(range->range);
        j["sigma_m"] = finiteOrNull(range->sigma);
        j["range_status"] = rangeStatusName(range->status);
        j["range_reason"] = range->reason;
        j["extrapolated"] = range->extrapolated;
      }
    }
    std::cout << j.dump(2) << "\n";
  } else {
    if (std::isfinite(m.disparity)) {
      std::printf(
          "disparity %.3f px (full resolution; left (%.1f, %.1f) -> right (%.2f, %.2f), "
          "vertical %+.2f)\n",
          m.disparity, m.left.x, m.left.y, m.right.x, m.right.y, m.verticalOffset);
      std::printf("score     %.4f (margin %.4f, second/best %.3f)\n", m.score, m.margin, m.ratio);
    }
    std::printf("valid     %s%s%s\n", m.valid ? "yes" : "no", m.valid ? "" : ": ",
                m.reason.c_str());
    if (range) {
      if (range->valid) {
        std::printf("range     %.3f m +- %.3f m (%s model%s)\n", range->range, range->sigma,
                    modelName.c_str(), range->extrapolated ? ", EXTRAPOLATED" : "");
      } else {
        std::printf("range     none: %s\n", range->reason.c_str());
      }
      if (range->extrapolated) std::printf("note      %s\n", range->reason.c_str());
    }
    std::printf("settings  %s, roll %.3f deg\n",
                CalibrationSettings::of(o, imageSize).describe().c_str(), o.rollDeg);
  }
  return ok ? app::kExitOk : kExitInvalid;
}

}  // namespace
}  // namespace vsr

namespace {

int mainImpl(int argc, char** argv) {
  vsr::Args args;
  CLI::App cli{"Stereo disparity (and range, with a calibration) of a left-image point (vsrover)"};
  cli.add_option("LEFT", args.left, "left image")->required();
  cli.add_option("RIGHT", args.right, "right image")->required();
  cli.add_option("X", args.x, "point column in LEFT (full-resolution pixels)")
      ->required()
      ->check(vsr::app::finiteWithin(-1e6, 1e6));
  cli.add_option("Y", args.y, "point row in LEFT (full-resolution pixels)")
      ->required()
      ->check(vsr::app::finiteWithin(-1e6, 1e6));
  cli.add_option("--calib", args.calib, "stereo calibration file (from vsr-calibrate)");
  vsr::app::addFrontEndFlags(cli, args.frontEnd);
  vsr::app::addDisparitySearchFlags(cli, args.search);
  cli.add_option("--model", args.model,
                 "range model of the calibration to use (default: its preferred)")
      ->check(CLI::IsMember({"inverse", "poly4"}));
  cli.add_flag("--json", args.json, "print one JSON object");
  if (const auto code = vsr::app::parseCommandLine(cli, argc, argv)) return *code;
  args.hasSubsample = cli.count("--subsample") > 0;
  args.hasTemplate = cli.count("--template") > 0;
  args.hasDog = cli.count("--dog") > 0;
  return vsr::app::runMain("vsr-range", [&] { return vsr::run(args); });
}

}  // namespace

int main(int argc, char** argv) {
  // Also catches what the command-line set-up itself throws.
  return vsr::app::runMain("vsr-range", [&] { return mainImpl(argc, argv); });
}
