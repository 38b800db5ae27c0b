// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/synthetic_captures.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <system_error>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vsrover/core/data_path.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/imageio/image_file.h"

namespace vsr::calib {
namespace fs = std::filesystem;
namespace {

// Forward map of the right camera: ideal position p -> R(p - c) + c + (dx, dy), R the
// counter-clockwise-on-screen rotation by rollDeg (vsr::rotatePoint's convention).
cv::Matx23d rightMap(const SynthCamera& cam, double shiftX, double ox, double oy) {
  const double a = cam.rollDeg * std::numbers::pi / 180.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  const double cx = (cam.imageSize.width - 1) / 2.0;
  const double cy = (cam.imageSize.height - 1) / 2.0;
  // p = (u + ox + shiftX, v + oy); p' = R (p - centre) + centre + (0, vertical offset)
  const double px = ox + shiftX - cx;
  const double py = oy - cy;
  return cv::Matx23d(c, s, c * px + s * py + cx,  //
                     -s, c, -s * px + c * py + cy + cam.verticalOffsetPx);
}

// Alpha-composites `layer` (warped by m) over `canvas` (float).
void composite(cv::Mat& canvas, const cv::Mat& layer, const cv::Matx23d& m) {
  cv::Mat warped;
  cv::Mat alpha;
  const cv::Mat ones(layer.size(), CV_32F, cv::Scalar(1.0));
  cv::Mat layerF;
  layer.convertTo(layerF, CV_32F);
  cv::warpAffine(layerF, warped, cv::Mat(m), canvas.size(), cv::INTER_CUBIC, cv::BORDER_CONSTANT);
  cv::warpAffine(ones, alpha, cv::Mat(m), canvas.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  canvas = canvas.mul(1.0 - alpha) + warped.mul(alpha);
}

GrayImage finish(const cv::Mat& canvas, double sigma, std::mt19937_64& rng) {
  cv::Mat f = canvas.clone();
  if (sigma > 0.0) {
    cv::Mat noise(f.size(), CV_32F);
    cv::RNG cvRng(rng());
    cvRng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
    f += noise;
  }
  cv::Mat out;
  f.convertTo(out, CV_8U);  // rounds and saturates
  GrayImage g(out.cols, out.rows);
  for (int y = 0; y < out.rows; ++y) {
    std::copy(out.ptr<std::uint8_t>(y), out.ptr<std::uint8_t>(y) + out.cols, g.row(y));
  }
  return g;
}

// A smooth, low-contrast "haze" behind the boards (distant, so shifted by d0 only).
cv::Mat hazeBackground(Size size) {
  cv::Mat bg(size.height, size.width, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      bg.at<float>(y, x) =
          static_cast<float>(70.0 + 60.0 * y / size.height + 8.0 * std::sin(x / 90.0));
    }
  }
  return bg;
}

}  // namespace

double SynthCamera::focalPx() const {
  return (imageSize.width / 2.0) / std::tan(hfovDeg * std::numbers::pi / 360.0);
}

double SynthCamera::disparityAt(double rangeM) const {
  return std::isinf(rangeM) ? distantDisparityPx
                            : focalPx() * baselineM / rangeM + distantDisparityPx;
}

void SynthCamera::validate() const {
  const auto bad = [](const std::string& m) { throw InvalidArgument("synthetic camera: " + m); };
  if (imageSize.width < 64 || imageSize.height < 64)
    bad("imageSize " + toString(imageSize) + " is below 64x64");
  if (!(hfovDeg > 1.0 && hfovDeg < 170.0))
    bad("hfovDeg " + formatNumber(hfovDeg) + " must be in (1, 170)");
  if (!(baselineM > 0.0 && baselineM < 10.0))
    bad("baselineM " + formatNumber(baselineM) + " must be in (0, 10)");
  if (!(std::abs(rollDeg) <= 10.0))
    bad("rollDeg " + formatNumber(rollDeg) + " must be in [-10, 10]");
  if (!(std::abs(distantDisparityPx) <= 50.0)) bad("distantDisparityPx must be in [-50, 50]");
  if (!(std::abs(verticalOffsetPx) <= 20.0)) bad("verticalOffsetPx must be in [-20, 20]");
}

void SynthOptions::validate() const {
  camera.validate();
  const auto bad = [](const std::string& m) { throw InvalidArgument("synthetic captures: " + m); };
  if (distances.empty()) bad("no distances");
  for (double z : distances) {
    if (std::isnan(z) || z <= 0.0)
      bad("distance " + formatNumber(z) + " must be > 0 (or infinity)");
    if (std::isfinite(z) && camera.disparityAt(z) > camera.imageSize.width - boardPx.width - 8) {
      bad("distance " + formatNumber(z) + " m is too close: disparity " +
          formatNumber(camera.disparityAt(z)) + " px leaves no room for a " + toString(boardPx) +
          " board in both images");
    }
  }
  if (textures.empty()) bad("no textures");
  if (boardPx.width < 16 || boardPx.height < 16 || boardPx.width >= camera.imageSize.width ||
      boardPx.height >= camera.imageSize.height) {
    bad("boardPx " + toString(boardPx) + " must be at least 16x16 and smaller than the image");
  }
  if (!(noiseSigma >= 0.0 && noiseSigma <= 50.0))
    bad("noiseSigma " + formatNumber(noiseSigma) + " must be in [0, 50]");
  if (!(distanceNoise >= 0.0 && distanceNoise <= 0.2)) bad("distanceNoise must be in [0, 0.2]");
  if (imageExtension != ".png" && imageExtension != ".jpg")
    bad("imageExtension must be .png or .jpg");
  if (jpegQuality < 1 || jpegQuality > 100) bad("jpegQuality must be in 1..100");
}

std::vector<SynthTarget> renderTargets(const SynthOptions& options) {
  options.validate();
  const SynthCamera& cam = options.camera;
  const Size size = cam.imageSize;
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> unitNormal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<cv::Mat> textures;
  for (const std::string& t : options.textures)
    textures.push_back(imageio::readGrayMat(findDataFile(t)));
  const cv::Mat haze = hazeBackground(size);

  std::vector<SynthTarget> out;
  int finiteIndex = 0;
  int distantIndex = 0;
  for (double z : options.distances) {
    SynthTarget t;
    t.trueDistance = z;
    t.trueDisparity = cam.disparityAt(z);
    const double d = t.trueDisparity;
    cv::Mat left;
    cv::Mat right;
    if (std::isinf(z)) {
      ++distantIndex;
      t.name = distantIndex == 1 ? "far" : "far" + std::to_string(distantIndex);
      // A textured scene at infinity filling the image, magnified to cover it.
      const cv::Mat tex = imageio::readGrayMat(findDataFile(options.distantTexture));
      const double k = std::max((size.width + 40.0) / tex.cols, (size.height + 40.0) / tex.rows);
      cv::Mat big;
      cv::resize(tex, big, cv::Size(), k, k, cv::INTER_CUBIC);
      const double ox = -(big.cols - size.width) / 2.0;
      const double oy = -(big.rows - size.height) / 2.0;
      left = cv::Mat(size.height, size.width, CV_32F, cv::Scalar(0.0));
      right = left.clone();
      composite(left, big, cv::Matx23d(1, 0, ox, 0, 1, oy));
      composite(right, big, rightMap(cam, -d, ox, oy));
      t.pixel = Point2d{(size.width - 1) / 2.0 + 8.0 * uniform(rng),
                        (size.height - 1) / 2.0 + 8.0 * uniform(rng)};
      t.measuredDistance = z;
    } else {
      ++finiteIndex;
      char name[16];
      std::snprintf(name, sizeof name, "t%02d", finiteIndex);
      t.name = name;
      const cv::Mat& tex = textures[static_cast<std::size_t>(finiteIndex - 1) % textures.size()];
      cv::Mat src = tex;
      if (tex.cols < options.boardPx.width + 2 || tex.rows < options.boardPx.height + 2) {
        const double k = std::max((options.boardPx.width + 2.0) / tex.cols,
                                  (options.boardPx.height + 2.0) / tex.rows);
        cv::resize(tex, src, cv::Size(), k, k, cv::INTER_CUBIC);
      }
      std::uniform_int_distribution<int> cx(0, src.cols - options.boardPx.width);
      std::uniform_int_distribution<int> cy(0, src.rows - options.boardPx.height);
      const cv::Mat board =
          src(cv::Rect(cx(rng), cy(rng), options.boardPx.width, options.boardPx.height)).clone();
      // Board centred on the target point; left and right boards symmetric about the centre.
      const double hw = (options.boardPx.width - 1) / 2.0;
      const double hh = (options.boardPx.height - 1) / 2.0;
      double x = (size.width - 1) / 2.0 + d / 2.0 + 20.0 * uniform(rng);
      x = std::clamp(x, hw + d + 6.0, size.width - 1 - hw - 6.0);
      const double y = (size.height - 1) / 2.0 + 60.0 * uniform(rng);
      t.pixel = Point2d{std::round(x * 2.0) / 2.0, std::round(y * 2.0) / 2.0};
      const double ox = t.pixel.x - hw;
      const double oy = t.pixel.y - hh;
      left = haze.clone();
      cv::warpAffine(haze, right, cv::Mat(rightMap(cam, -cam.distantDisparityPx, 0.0, 0.0)),
                     haze.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      composite(left, board, cv::Matx23d(1, 0, ox, 0, 1, oy));
      composite(right, board, rightMap(cam, -d, ox, oy));
      t.measuredDistance = z * (1.0 + options.distanceNoise * unitNormal(rng));
      t.measuredDistance = std::round(t.measuredDistance * 1000.0) / 1000.0;  // mm, as written down
    }
    t.left = finish(left, options.noiseSigma, rng);
    t.right = finish(right, options.noiseSigma, rng);
    out.push_back(std::move(t));
  }
  return out;
}

CaptureSet writeCaptureSet(const fs::path& dir, const SynthOptions& options,
                           const std::string& description) {
  const std::vector<SynthTarget> targets = renderTargets(options);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create folder '" + dir.string() + "': " + ec.message());
  CaptureSet set;
  set.manifest = dir / "manifest.yaml";
  set.description = description;
  set.imageSize = options.camera.imageSize;
  set.camera =
      CaptureCamera{options.camera.baselineM, options.camera.hfovDeg, options.camera.vfovDeg};
  const std::vector<int> params =
      options.imageExtension == ".jpg"
          ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, options.jpegQuality}
          : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 9};
  for (const SynthTarget& t : targets) {
    CaptureTarget c;
    c.name = t.name;
    c.left = dir / (t.name + "_left" + options.imageExtension);
    c.right = dir / (t.name + "_right" + options.imageExtension);
    for (const auto& [path, img] : {std::pair{c.left, &t.left}, std::pair{c.right, &t.right}}) {
      const cv::Mat m(img->height(), img->width(), CV_8UC1,
                      const_cast<std::uint8_t*>(img->data()));  // NOLINT
      if (!cv::imwrite(path.string(), m, params))
        throw IoError("cannot write '" + path.string() + "'");
    }
    if (options.writePixels) {
      c.pixel = t.pixel;
    } else {
      c.region = Rect{static_cast<int>(t.pixel.x) - 60, static_cast<int>(t.pixel.y) - 50, 120, 100};
    }
    c.distance = t.measuredDistance;
    set.targets.push_back(c);
  }
  saveCaptureManifest(set);
  return set;
}

fs::path findDataFile(const std::string& name) {
  return DataPath::standard().find(name);
}

}  // namespace vsr::calib
