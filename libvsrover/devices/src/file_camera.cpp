// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/devices/file_camera.h"

#include <algorithm>
#include <cmath>
#include <glob.h>
#include <numbers>
#include <thread>

#include "realtime.h"

#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"

namespace vsr::devices {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> globSorted(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<fs::path> out;
  if (rc == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  }
  globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

FilePairs pairsInFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw IoError("image folder '" + dir.string() + "' does not exist");
  std::vector<fs::path> lefts;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find("_left.") != std::string::npos) lefts.push_back(e.path());
  }
  std::sort(lefts.begin(), lefts.end());
  FilePairs pairs;
  for (const fs::path& l : lefts) {
    std::string name = l.filename().string();
    name.replace(name.rfind("_left."), 6, "_right.");
    const fs::path r = l.parent_path() / name;
    if (!fs::exists(r))
      throw IoError("'" + l.string() + "' has no right image '" + r.string() + "'");
    pairs.emplace_back(l, r);
  }
  if (pairs.empty()) {
    throw IoError("no NAME_left.EXT / NAME_right.EXT image pairs in '" + dir.string() + "'");
  }
  return pairs;
}

FilePairs pairsFromGlobs(const std::string& leftPattern, const std::string& rightPattern) {
  const auto l = globSorted(leftPattern);
  const auto r = globSorted(rightPattern);
  if (l.empty()) throw IoError("no file matches the left pattern '" + leftPattern + "'");
  if (l.size() != r.size()) {
    throw IoError("the left pattern '" + leftPattern + "' matches " + std::to_string(l.size()) +
                  " files, the right pattern '" + rightPattern + "' " + std::to_string(r.size()));
  }
  FilePairs pairs;
  for (std::size_t i = 0; i < l.size(); ++i) pairs.emplace_back(l[i], r[i]);
  return pairs;
}

robot::CameraModel modelFromFov(int width, int height, double hfovDeg, double vfovDeg,
                                double baseline) {
  if (!(hfovDeg > 1.0 && hfovDeg < 170.0) || !(vfovDeg > 1.0 && vfovDeg < 170.0)) {
    throw InvalidArgument("fields of view " + std::to_string(hfovDeg) + " x " +
                          std::to_string(vfovDeg) + " deg are outside (1, 170)");
  }
  if (!(baseline > 0.0))
    throw InvalidArgument("baseline " + std::to_string(baseline) + " m is not positive");
  robot::CameraModel m;
  m.width = width;
  m.height = height;
  m.px = 0.5 * width / std::tan(0.5 * hfovDeg * std::numbers::pi / 180.0);
  m.py = 0.5 * height / std::tan(0.5 * vfovDeg * std::numbers::pi / 180.0);
  m.u0 = 0.5 * (width - 1);
  m.v0 = 0.5 * (height - 1);
  m.baseline = baseline;
  return m;
}

FileStereoCamera::FileStereoCamera(FilePairs pairs, const robot::CameraModel& model, double rate,
                                   bool loop)
    : pairs_(std::move(pairs)), model_(model), loop_(loop), due_(std::chrono::steady_clock::now()) {
  if (!(rate >= 0.01 && rate <= 1000.0)) {
    throw InvalidArgument("camera rate " + std::to_string(rate) + " Hz is outside 0.01 .. 1000");
  }
  if (pairs_.empty()) throw InvalidArgument("no image pairs to replay");
  period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate));
}

bool FileStereoCamera::grab(robot::StereoFrame& frame, double timeoutSeconds) {
  if (finished()) return false;
  const auto now = std::chrono::steady_clock::now();
  if (due_ > now + std::chrono::duration<double>(timeoutSeconds)) {
    std::this_thread::sleep_for(std::chrono::duration<double>(timeoutSeconds));
    return false;
  }
  std::this_thread::sleep_until(due_);
  // Keep the rate; after a stall, restart from now rather than bursting.
  due_ = std::max(due_ + period_, std::chrono::steady_clock::now());
  if (next_ >= pairs_.size()) next_ = 0;
  const auto& [l, r] = pairs_[next_++];
  frame.left = imageio::readGrayImage(l);
  frame.right = imageio::readGrayImage(r);
  for (const GrayImage* img : {&frame.left, &frame.right}) {
    if (img->width() != model_.width || img->height() != model_.height) {
      throw SizeError("image " + (img == &frame.left ? l : r).string() + " is " +
                      std::to_string(img->width()) + "x" + std::to_string(img->height()) +
                      ", the camera model " + std::to_string(model_.width) + "x" +
                      std::to_string(model_.height));
    }
  }
  frame.time = detail::realtimeNow();
  frame.sequence = ++sequence_;
  return true;
}

}  // namespace vsr::devices
