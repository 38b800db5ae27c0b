// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-calibrate CAPTURE_DIR -o calib.yaml [--model inverse|poly4|both] [--plot fig.png]
//               [--subsample WxH|none] [--template WxH] [--dog A,B] [--max-disparity N]
//               [--min-disparity N] [--vertical-tolerance N] [--loss none|huber|cauchy]
//               [--loss-scale S] [--roll auto|DEG] [--roll-range DEG] [--preferred MODEL]
//               [--report FILE] [--csv FILE] [--config options.yaml] [--quiet]
//
// The twelve-target stereo range calibration: measures each target's disparity (after
// estimating the relative camera roll on the distant targets), fits the range models with
// Ceres, prints the report and writes the calibration file. docs/calibration.md explains the
// capture procedure, the formats and how to read the report.
#include <cstdio>
#include <iostream>
#include <optional>
#include <set>
#include <string>

#include <CLI/CLI.hpp>

#include "calibration_plot.h"

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/report/files.h"
#include "vsrover/report/progress.h"
#include "vsrover/stereo/calibrate.h"
#include "vsrover/stereo/stereo_yaml.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/correlator_flags.h"

namespace vsr {
namespace {

struct Args {
  std::string captures;
  std::string output;
  std::string model = "both";
  std::string preferred = "inverse";
  std::string plot;
  std::string reportFile;
  std::string csv;
  app::FrontEndFlags frontEnd;
  app::DisparitySearchFlags search;
  std::string loss = "none";
  double lossScale = 0.0;
  std::string roll = "auto";
  double rollRange = 3.0;
  std::string config;
  bool quiet = false;
  std::set<std::string> given;  // flags given on the command line (they override --config)
};

double parseNumber(const std::string& flag, const std::string& text) {
  const std::optional<double> v = parseFiniteNumber(text);
  if (!v) throw InvalidArgument(flag + " '" + formatExcerpt(text) + "' is not a number");
  return *v;
}

int run(const Args& args) {
  CalibrationOptions o;
  if (!args.config.empty()) config::read(config::loadFile(args.config), o);
  const auto given = [&](const char* flag) { return args.given.count(flag) > 0; };
  if (given("--subsample"))
    o.correlator.frontEnd.subsample = config::parseSubsample(args.frontEnd.subsample);
  if (given("--template")) o.correlator.templateSize = config::parseSize(args.frontEnd.templ);
  if (given("--dog")) o.correlator.frontEnd.dog = config::parseDog(args.frontEnd.dog);
  if (given("--max-disparity")) o.correlator.maxDisparity = args.search.maxDisparity;
  if (given("--min-disparity")) o.correlator.minDisparity = args.search.minDisparity;
  if (given("--vertical-tolerance")) o.correlator.verticalTolerance = args.search.verticalTolerance;
  if (given("--model")) {
    if (args.model == "both") {
      o.models = {RangeModelKind::kInverse, RangeModelKind::kPoly4};
    } else {
      o.models = {parseRangeModelKind(args.model)};
      o.preferred = o.models.front();
    }
  }
  if (given("--preferred")) o.preferred = parseRangeModelKind(args.preferred);
  if (given("--loss")) o.fit.loss = parseRobustLoss(args.loss);
  if (given("--loss-scale")) o.fit.lossScale = args.lossScale;
  if (given("--roll")) {
    o.roll.estimate = args.roll == "auto";
    if (!o.roll.estimate) o.roll.fixedDeg = parseNumber("--roll", args.roll);
  }
  if (given("--roll-range")) o.roll.rangeDeg = args.rollRange;
  o.validate();

  const CaptureSet set = loadCaptureSet(args.captures);
  // No output may replace the manifest, an image of the set or the options file.
  report::FileRoles roles;
  roles.inputFiles = {set.manifest, args.config};
  for (const CaptureTarget& t : set.targets) {
    roles.inputFiles.push_back(t.left);
    roles.inputFiles.push_back(t.right);
  }
  roles.outputFiles = {args.output, args.plot, args.reportFile, args.csv};
  report::refuseInputOverwrite(roles);
  CalibrationResult result;
  {
    report::ProgressOptions po;
    po.quiet = args.quiet;
    report::Progress progress("calibrating", set.targets.size() + 2, po);
    result = calibrate(set, o, [&](int done, int, const std::string&) {
      progress.update(static_cast<std::uint64_t>(done));
    });
    progress.finish();
  }
  result.calibration.createdBy = "vsr-calibrate " VSR_VERSION;
  result.calibration.save(args.output);
  const std::string text = result.fullReport();
  std::fputs(text.c_str(), stdout);
  for (const std::string& w : result.warnings)
    std::fprintf(stderr, "vsr-calibrate: warning: %s\n", w.c_str());
  if (!args.reportFile.empty()) report::writeTextFile(args.reportFile, text);
  if (!args.plot.empty()) calib::saveCalibrationPlot(result, args.plot);
  if (!args.csv.empty()) calib::saveCalibrationCsv(result, args.csv);
  std::printf("wrote %s%s%s\n", args.output.c_str(), args.plot.empty() ? "" : " and ",
              args.plot.c_str());
  return app::kExitOk;
}

}  // namespace
}  // namespace vsr

namespace {

int mainImpl(int argc, char** argv) {
  vsr::Args args;
  CLI::App cli{"Stereo range calibration from a twelve-target capture set (vsrover)"};
  cli.add_option("CAPTURE_DIR", args.captures,
                 "capture set folder (manifest.yaml / manifest.csv) or manifest file")
      ->required();
  cli.add_option("-o,--output", args.output, "calibration file to write (YAML)")->required();
  cli.add_option("--model", args.model, "inverse, poly4 or both")
      ->check(CLI::IsMember({"inverse", "poly4", "both"}))
      ->capture_default_str();
  cli.add_option("--preferred", args.preferred, "model used for ranging when both are fitted")
      ->check(CLI::IsMember({"inverse", "poly4"}))
      ->capture_default_str();
  cli.add_option("--plot", args.plot, "write the Figure-4-like calibration plot (PNG)");
  cli.add_option("--report", args.reportFile, "also write the text report to this file");
  cli.add_option("--csv", args.csv, "write the per-target numbers as CSV");
  vsr::app::addFrontEndFlags(cli, args.frontEnd);
  vsr::app::addDisparitySearchFlags(cli, args.search);
  cli.add_option("--loss", args.loss, "robust loss: none, huber or cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
      ->capture_default_str();
  cli.add_option("--loss-scale", args.lossScale,
                 "loss scale (0: 0.5 px for inverse, 0.02 for poly4)")
      ->capture_default_str();
  cli.add_option("--roll", args.roll,
                 "auto (estimate on distant targets) or a fixed roll in degrees")
      ->capture_default_str();
  cli.add_option("--roll-range", args.rollRange, "roll search range +-DEG")->capture_default_str();
  cli.add_option("--config", args.config,
                 "calibration options as YAML (docs/calibration.md); flags override it");
  cli.add_flag("-q,--quiet", args.quiet, "no progress output");
  if (const auto code = vsr::app::parseCommandLine(cli, argc, argv)) return *code;
  for (const CLI::Option* opt : cli.get_options()) {
    if (opt->count() > 0 && !opt->get_lnames().empty())
      args.given.insert("--" + opt->get_lnames().front());
  }
  return vsr::app::runMain("vsr-calibrate", [&] { return vsr::run(args); });
}

}  // namespace

int main(int argc, char** argv) {
  // Also catches what the command-line set-up itself throws.
  return vsr::app::runMain("vsr-calibrate", [&] { return mainImpl(argc, argv); });
}
