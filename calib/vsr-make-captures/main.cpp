// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-make-captures DIR [--seed N] [--roll DEG] [--noise SIGMA] [--distances 2,3,...,inf]
//                       [--png] [--regions]
//
// The interim (real-texture) capture-set generator: writes a twelve-target calibration capture
// set (stereo pairs of real-texture boards at known distances, by the pinhole stereo relation,
// with noise, a small relative roll and one distant target) and its manifest.yaml into DIR. It
// made the shipped set before the simulator existed; the shipped set data/calib/twelve-targets
// is now rendered by `vsr-sim capture-calibration`, and this tool remains for sets with exactly
// known disparities. docs/calibration.md describes the format.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "vsrover/core/error.h"
#include "vsrover/report/files.h"
#include "vsrover/stereo/synthetic_captures.h"
#include "vsrover_app/cli.h"

namespace {

std::vector<double> parseDistances(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "inf" || item == ".inf") {
      out.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !std::isfinite(v) || v <= 0.0) {
      throw vsr::InvalidArgument("--distances: '" + item + "' is not a positive distance or inf");
    }
    out.push_back(v);
  }
  if (out.empty()) throw vsr::InvalidArgument("--distances: no distance given");
  return out;
}

}  // namespace

namespace {

int mainImpl(int argc, char** argv) {
  vsr::calib::SynthOptions o;
  std::string dir;
  std::string distances;
  std::string description =
      "Interim synthetic twelve-target set: real-texture boards placed by the pinhole stereo "
      "relation (28 deg HFOV at 640 px, 0.25 m baseline), sensor noise, relative roll, one "
      "distant target. Made by vsr-make-captures.";
  bool jpg = false;
  bool regions = false;
  CLI::App cli{
      "Write a synthetic twelve-target stereo calibration capture set (interim generator: "
      "real-texture boards by the pinhole stereo relation; the shipped set is the simulator's)"};
  cli.add_option("DIR", dir, "output folder (created)")->required();
  cli.add_option("--seed", o.seed, "random seed")->capture_default_str();
  cli.add_option("--roll", o.camera.rollDeg, "relative roll of the right camera, degrees")
      ->capture_default_str();
  cli.add_option("--distant-disparity", o.camera.distantDisparityPx,
                 "disparity at infinity d0, pixels")
      ->capture_default_str();
  cli.add_option("--vertical-offset", o.camera.verticalOffsetPx,
                 "vertical misalignment of the right image, rows")
      ->capture_default_str();
  cli.add_option("--noise", o.noiseSigma, "sensor noise sigma, grey levels")->capture_default_str();
  cli.add_option("--distance-noise", o.distanceNoise,
                 "relative error of the written distances (sigma)")
      ->capture_default_str();
  cli.add_option("--distances", distances, "comma-separated metres, inf for a distant target");
  cli.add_option("--description", description, "manifest description");
  cli.add_flag("--png", jpg, "write PNG images (larger, no JPEG artefacts) instead of JPEG");
  cli.add_flag("--regions", regions, "write a region per target instead of a pixel");
  if (const auto code = vsr::app::parseCommandLine(cli, argc, argv)) return *code;
  return vsr::app::runMain("vsr-make-captures", [&] {
    if (!distances.empty()) o.distances = parseDistances(distances);
    if (jpg) o.imageExtension = ".png";
    o.writePixels = !regions;
    // The set may not be written into the folder of a texture it is made from.
    vsr::report::FileRoles roles;
    for (const std::string& name : o.textures) {
      roles.inputFiles.push_back(vsr::calib::findDataFile(name));
    }
    roles.inputFiles.push_back(vsr::calib::findDataFile(o.distantTexture));
    for (const std::filesystem::path& f : roles.inputFiles) {
      roles.inputFolders.push_back(f.parent_path());
    }
    roles.outputFolders = {dir};
    vsr::report::refuseInputOverwrite(roles);
    const vsr::CaptureSet set = vsr::calib::writeCaptureSet(dir, o, description);
    std::printf(
        "wrote %zu targets to %s (f = %.2f px, f*B = %.2f px*m, d0 = %.2f px, roll %.2f deg)\n",
        set.targets.size(), set.manifest.string().c_str(), o.camera.focalPx(),
        o.camera.focalPx() * o.camera.baselineM, o.camera.distantDisparityPx, o.camera.rollDeg);
    return vsr::app::kExitOk;
  });
}

}  // namespace

int main(int argc, char** argv) {
  // Also catches what the command-line set-up itself throws.
  return vsr::app::runMain("vsr-make-captures", [&] { return mainImpl(argc, argv); });
}
