// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-correlator-demo [--out DIR] [--image NAME] [--frames N]
//
// The correlator at work on real imagery (the project's first demo; the README's main job is
// now vsr-demo, the simulated traverse): a 640x480 camera window pans across a real photograph
// (opencv-doc's aloe scene) with sub-pixel steps, sensor noise and a slow brightness drift; the
// feature designated in the first frame is found again in every frame by the packed
// sign-of-DoG correlator, and the result is compared with the known motion.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "vsrover/core/data_path.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/files.h"
#include "vsrover/report/plot.h"
#include "vsrover/report/png.h"
#include "vsrover/report/progress.h"
#include "vsrover/report/sign_image_png.h"
#include "vsrover/report/surface_png.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover_app/cli.h"

namespace vsr {
namespace {
namespace fs = std::filesystem;

struct Args {
  std::string out = "out/correlator-demo";
  std::string image = "aloeL.jpg";
  int frames = 60;
};

// Camera window origin in the photograph at frame k of n: the head pans right, comes back
// and tilts, in sub-pixel steps of up to ~8 px per frame (the "truth" of the demo).
cv::Point2d windowOrigin(int k, int n) {
  const double phase = 2.0 * 3.14159265358979 * k / n;
  return {300.0 + 150.0 * std::sin(phase) + 3.0 * std::sin(5.3 * phase),
          300.0 + 90.0 * std::sin(0.5 * phase) + 2.0 * std::cos(7.1 * phase)};
}

// The camera frame: the photograph shifted by a sub-pixel origin (bicubic), with gain drift and
// sensor noise.
cv::Mat cameraFrame(const cv::Mat& photo, cv::Point2d origin, double gain, std::mt19937& rng) {
  const cv::Matx23d shift(1, 0, -origin.x, 0, 1, -origin.y);
  cv::Mat frame;
  cv::warpAffine(photo, frame, cv::Mat(shift), cv::Size(640, 480), cv::INTER_CUBIC,
                 cv::BORDER_REFLECT101);
  cv::Mat f;
  frame.convertTo(f, CV_32F, gain);
  cv::Mat noise(f.size(), CV_32F);
  cv::randn(noise, 0.0, 2.0 + static_cast<double>(rng() % 3));
  f += noise;
  f.convertTo(frame, CV_8U);
  return frame;
}

// The most textured 32x32 patch near the centre of the sign image (what the operator would click).
Point2d designate(const SignImage& s) {
  double bestScore = -1;
  Point2d best{s.width() / 2.0, s.height() / 2.0};
  Correlator c;
  for (int y = s.height() / 2 - 8; y <= s.height() / 2 + 8; y += 2) {
    for (int x = s.width() / 2 - 8; x <= s.width() / 2 + 8; x += 2) {
      const SignTemplate t = SignTemplate::cut(s, x, y);
      const TextureReport r = t.texture();
      if (!assessTexture(r).textured) continue;
      const double score = r.strongFraction.value_or(0) * (1.0 - c.search(t, s).ratio());
      if (score > bestScore) {
        bestScore = score;
        best = Point2d{static_cast<double>(x), static_cast<double>(y)};
      }
    }
  }
  return best;
}

int run(const Args& args) {
  if (args.frames < 2 || args.frames > 10000) {
    throw InvalidArgument("--frames " + std::to_string(args.frames) + " is outside 2..10000");
  }
  const fs::path out(args.out);
  fs::create_directories(out);
  const cv::Mat photo = imageio::readGrayMat(DataPath::standard().find(args.image));
  std::printf(
      "vsr-correlator-demo: correlator demo on %s (%dx%d): a 640x480 camera pans %d frames\n",
      args.image.c_str(), photo.cols, photo.rows, args.frames);

  std::mt19937 rng(1997);
  SignFrontEnd frontEnd;  // the paper's settings: 128x120, DoG 10/14
  Correlator correlator;
  const cv::Point2d o0 = windowOrigin(0, args.frames);
  const cv::Mat first = cameraFrame(photo, o0, 1.0, rng);
  const SignImage firstSigns = frontEnd.process(view(first));
  report::saveGray(out / "frame.png", view(first));
  report::saveSignImage(out / "sign_image.png", firstSigns, 4);
  const Point2d anchor = designate(firstSigns);
  const SignTemplate templ =
      SignTemplate::cut(firstSigns, static_cast<int>(anchor.x), static_cast<int>(anchor.y));
  const Point2d featureCam = firstSigns.toSource(anchor);  // camera pixels in frame 0
  const cv::Point2d featurePhoto{featureCam.x + o0.x, featureCam.y + o0.y};
  std::printf("designated the feature at (%.1f, %.1f) of the first frame (texture %.0f%% strong)\n",
              featureCam.x, featureCam.y, 100 * templ.texture().strongFraction.value_or(0));

  report::CsvWriter csv(out / "track.csv", {"frame", "true_x", "true_y", "found_x", "found_y",
                                            "error_px", "score", "ratio", "search_us"});
  std::vector<double> frame, errX, errY, score;
  double sumErr = 0;
  double maxErr = 0;
  double sumUs = 0;
  int lost = 0;
  report::Progress progress("tracking", static_cast<std::uint64_t>(args.frames));
  for (int k = 0; k < args.frames; ++k) {
    const cv::Point2d o = windowOrigin(k, args.frames);
    const double gain = 1.0 - 0.3 * k / args.frames;  // the sun goes in
    const cv::Mat img = cameraFrame(photo, o, gain, rng);
    const SignImage signs = frontEnd.process(view(img));
    const auto t0 = std::chrono::steady_clock::now();
    const Match m = correlator.search(templ, signs);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (k == args.frames / 2) report::saveSurface(out / "surface.png", correlator.surface(), &m);
    const Point2d found = signs.toSource(m.position);  // camera pixels
    const double tx = featurePhoto.x - o.x;
    const double ty = featurePhoto.y - o.y;
    const double err = std::hypot(found.x - tx, found.y - ty);
    lost += err > 5.0 ? 1 : 0;
    sumErr += err;
    maxErr = std::max(maxErr, err);
    sumUs += us;
    csv.row(k, tx, ty, found.x, found.y, err, m.best.score, m.ratio(), us);
    frame.push_back(k);
    errX.push_back(found.x - tx);
    errY.push_back(found.y - ty);
    score.push_back(m.normalizedScore());
    progress.update(static_cast<std::uint64_t>(k + 1));
  }
  progress.finish();
  csv.close();

  report::Plot plot;
  plot.title("Feature position error over the pan (camera pixels, 640x480)")
      .xlabel("frame")
      .ylabel("found - true [px]")
      .line("x error", frame, errX)
      .line("y error", frame, errY)
      .hline(0.0);
  plot.save(out / "track.png");
  report::Plot scores;
  scores.title("Correlation peak (normalised score)").xlabel("frame").ylabel("score / 1024");
  scores.linePoints("peak", frame, score).yrange(0.5, 1.0).hline(0.5, "unrelated patterns");
  scores.save(out / "score.png");

  nlohmann::json summary{{"demo", "correlator on a panning real image"},
                         {"image", args.image},
                         {"frames", args.frames},
                         {"mean_error_px", sumErr / args.frames},
                         {"max_error_px", maxErr},
                         {"frames_off_by_more_than_5px", lost},
                         {"mean_search_us", sumUs / args.frames},
                         {"kernel", std::string(kernelName(correlator.kernel()))}};
  report::writeTextFile(out / "summary.json", summary.dump(2));
  std::printf(
      "tracked %d frames: mean error %.2f px, max %.2f px, %d frames off by > 5 px; "
      "search %.0f us/frame (%s kernel)\n",
      args.frames, sumErr / args.frames, maxErr, lost, sumUs / args.frames,
      std::string(kernelName(correlator.kernel())).c_str());
  std::printf(
      "report: %s/ (summary.json, track.csv, track.png, score.png, frame.png, "
      "sign_image.png, surface.png)\n",
      out.string().c_str());
  return lost == 0 ? app::kExitOk : app::kExitError;
}

}  // namespace
}  // namespace vsr

int main(int argc, char** argv) {
  vsr::Args args;
  CLI::App cli{"vsr-correlator-demo: the packed sign-of-DoG correlator on a panned photograph"};
  cli.add_option("--out", args.out, "report folder")->capture_default_str();
  cli.add_option("--image", args.image, "photograph to pan across (a data file name or path)")
      ->capture_default_str();
  cli.add_option("--frames", args.frames, "number of frames")->capture_default_str();
  if (const auto code = vsr::app::parseCommandLine(cli, argc, argv)) return *code;
  return vsr::app::runMain("vsr-correlator-demo", [&] { return vsr::run(args); });
}
