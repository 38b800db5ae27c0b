// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-match REF_IMAGE X Y IMAGE [--template WxH] [--subsample WxH|none] [--dog A,B]
//           [--roi x,y,w,h] [--surface out.png] [--json]
//
// Cuts the sign template centred at (X, Y) of REF_IMAGE (full-resolution pixels) and prints where
// that point is found in IMAGE (full-resolution, sub-pixel), with the score, normalised score,
// second peak and ratio.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/report/files.h"
#include "vsrover/report/surface_png.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/correlator_flags.h"

namespace vsr {
namespace {

struct Args {
  std::string reference;
  double x = 0.0;
  double y = 0.0;
  std::string image;
  app::FrontEndFlags frontEnd;
  std::string roi;
  std::string surface;
  std::string kernel = "auto";
  std::string subpixel = "equiangular";
  bool json = false;
};

// Anchor positions (sign-image pixels) whose camera-image position lies inside `roi`.
Rect anchorsInside(const SignImage& s, const Rect& roi) {
  const Point2d a = s.fromSource(Point2d{static_cast<double>(roi.x), static_cast<double>(roi.y)});
  const Point2d b = s.fromSource(
      Point2d{static_cast<double>(roi.right() - 1), static_cast<double>(roi.bottom() - 1)});
  const int x0 = static_cast<int>(std::ceil(a.x));
  const int y0 = static_cast<int>(std::ceil(a.y));
  const int x1 = static_cast<int>(std::floor(b.x));
  const int y1 = static_cast<int>(std::floor(b.y));
  if (x1 < x0 || y1 < y0) {
    throw InvalidArgument("--roi " + toString(roi) +
                          " is smaller than one sign-image pixel at this subsampling");
  }
  return Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

int run(const Args& args) {
  // The heat map may not replace an image it is made from.
  report::FileRoles roles;
  roles.inputFiles = {args.reference, args.image};
  roles.outputFiles = {args.surface};
  report::refuseInputOverwrite(roles);
  FrontEndOptions fe;
  fe.subsample = config::parseSubsample(args.frontEnd.subsample);
  fe.dog = config::parseDog(args.frontEnd.dog);
  const Size templSize = config::parseSize(args.frontEnd.templ);
  SearchOptions search;
  search.subpixel = parseSubpixelMethod(args.subpixel);

  const cv::Mat ref = imageio::readGrayMat(args.reference);
  const cv::Mat img = imageio::readGrayMat(args.image);
  if (!std::isfinite(args.x) || !std::isfinite(args.y) || args.x < 0 || args.y < 0 ||
      args.x > ref.cols - 1 || args.y > ref.rows - 1) {
    throw InvalidArgument("point (" + std::to_string(args.x) + ", " + std::to_string(args.y) +
                          ") is outside the " + std::to_string(ref.cols) + "x" +
                          std::to_string(ref.rows) + " reference image");
  }
  if (fe.subsample && (ref.cols != img.cols || ref.rows != img.rows)) {
    throw SizeError("REF_IMAGE is " + std::to_string(ref.cols) + "x" + std::to_string(ref.rows) +
                    " but IMAGE is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                    ": with subsampling both must have the same size");
  }

  SignFrontEnd frontEnd(fe);
  const SignImage refSigns = frontEnd.process(view(ref));
  const SignImage imgSigns = frontEnd.process(view(img));
  const Point2d p = refSigns.fromSource(Point2d{args.x, args.y});
  const int ax = static_cast<int>(std::lround(p.x));
  const int ay = static_cast<int>(std::lround(p.y));
  SignTemplate templ;
  try {
    templ = SignTemplate::cut(refSigns, ax, ay, templSize);
  } catch (const SizeError& e) {
    throw SizeError("cannot cut the template at (" + std::to_string(args.x) + ", " +
                    std::to_string(args.y) + ") of REF_IMAGE: " + e.what());
  }
  if (!args.roi.empty()) search.window = anchorsInside(imgSigns, app::parseRect(args.roi));

  Correlator correlator(parseKernel(args.kernel));
  const Match m = correlator.search(templ, imgSigns, search);
  // The point keeps its offset from the template anchor: found = X + scale * displacement.
  const Point2d found{args.x + refSigns.scaleX() * (m.position.x - ax),
                      args.y + refSigns.scaleY() * (m.position.y - ay)};
  const auto toImage = [&](const Peak& pk) {
    return Point2d{args.x + refSigns.scaleX() * (pk.x - ax),
                   args.y + refSigns.scaleY() * (pk.y - ay)};
  };
  const TextureReport texture = templ.texture();
  const TextureVerdict verdict = assessTexture(texture);
  if (!verdict.textured) std::cerr << "vsr-match: warning: " << verdict.reason << "\n";
  if (!args.surface.empty()) report::saveSurface(args.surface, correlator.surface(), &m);

  if (args.json) {
    nlohmann::json j;
    j["found"] = {{"x", found.x}, {"y", found.y}};
    j["score"] = m.best.score;
    j["max_score"] = m.maxScore;
    j["normalized_score"] = m.normalizedScore();
    if (m.second) {
      const Point2d s = toImage(*m.second);
      j["second"] = {{"x", s.x}, {"y", s.y}, {"score", m.second->score}};
    } else {
      j["second"] = nullptr;
    }
    j["ratio"] = m.ratio();
    j["margin"] = m.margin();
    j["textured"] = verdict.textured;
    j["texture"] = {{"strong_fraction", texture.strongFraction.value_or(std::nan(""))},
                    {"sign_balance", texture.signBalance}};
    if (!verdict.textured) j["texture_warning"] = verdict.reason;
    j["sign_image"] = {{"width", imgSigns.width()}, {"height", imgSigns.height()}};
    j["anchor"] = {{"x", m.position.x}, {"y", m.position.y}};
    j["settings"] = {{"template", args.frontEnd.templ},
                     {"subsample", args.frontEnd.subsample},
                     {"dog", args.frontEnd.dog},
                     {"kernel", std::string(kernelName(correlator.kernel()))},
                     {"subpixel", args.subpixel}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("found     %.2f %.2f\n", found.x, found.y);
    std::printf("score     %d / %d (%.3f)\n", m.best.score, m.maxScore, m.normalizedScore());
    if (m.second) {
      const Point2d s = toImage(*m.second);
      std::printf("second    %d at %.1f %.1f   ratio %.3f   margin %d\n", m.second->score, s.x, s.y,
                  m.ratio(), m.margin());
    } else {
      std::printf("second    none outside the exclusion radius\n");
    }
    std::printf("template  %s at (%d, %d) of the %s sign image, DoG %d/%d, kernel %s\n",
                toString(templSize).c_str(), ax, ay, toString(imgSigns.size()).c_str(),
                fe.dog.inner, fe.dog.outer, std::string(kernelName(correlator.kernel())).c_str());
  }
  return app::kExitOk;
}

}  // namespace
}  // namespace vsr

int main(int argc, char** argv) {
  vsr::Args args;
  CLI::App cli{"Find a sign-of-DoG template from REF_IMAGE in IMAGE (vsrover correlator)"};
  cli.add_option("REF_IMAGE", args.reference, "image the template is cut from")->required();
  cli.add_option("X", args.x, "template centre, column (full-resolution pixels)")
      ->required()
      ->check(vsr::app::finiteWithin(-1e6, 1e6));
  cli.add_option("Y", args.y, "template centre, row (full-resolution pixels)")
      ->required()
      ->check(vsr::app::finiteWithin(-1e6, 1e6));
  cli.add_option("IMAGE", args.image, "image to search")->required();
  vsr::app::addFrontEndFlags(cli, args.frontEnd);
  cli.add_option("--roi", args.roi, "search only where the centre is inside x,y,w,h of IMAGE");
  cli.add_option("--surface", args.surface, "write the correlation surface as a PNG heat map");
  cli.add_option("--kernel", args.kernel, "auto, scalar, popcnt, avx2 or avx512")
      ->capture_default_str();
  cli.add_option("--subpixel", args.subpixel, "equiangular, parabola or none")
      ->capture_default_str();
  cli.add_flag("--json", args.json, "print one JSON object");
  if (const auto code = vsr::app::parseCommandLine(cli, argc, argv)) return *code;
  return vsr::app::runMain("vsr-match", [&] { return vsr::run(args); });
}
