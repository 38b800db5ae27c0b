// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-track: tracks a designated point through image files (or a video) with
// vsrSignCorrelationTracker and writes its per-frame position.
//
//   vsr-track --init X,Y FRAMES... [--config track.yaml] [--preset paper|default]
//             [--out track.csv] [--overlay DIR] [--json]
//
// FRAMES: image files in order, a glob pattern ("frames/*.png", quoted so the program expands
// it, sorted by name), a folder (its images, sorted), or one video file (read through OpenCV).
// The first frame is the designation frame; X,Y is the designated pixel in it (column, row,
// full resolution, sub-pixel allowed).
#include <algorithm>
#include <cstdio>
#include <fnmatch.h>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/files.h"
#include "vsrover/report/overlay.h"
#include "vsrover/report/palette.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/track/sign_correlation_tracker.h"
#include "vsrover/track/tracker_yaml.h"
#include "vsrover_app/cli.h"

namespace fs = std::filesystem;

namespace {

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".pgm", ".ppm", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pnm"}) {
    if (ext == e) return true;
  }
  return false;
}

bool isVideoFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".avi", ".mp4", ".mkv", ".mov", ".webm", ".mpg", ".mpeg"}) {
    if (ext == e) return true;
  }
  return false;
}

// Expands the FRAMES arguments: files as given, globs and folders sorted by name.
std::vector<fs::path> expandFrames(const std::vector<std::string>& args) {
  std::vector<fs::path> out;
  for (const std::string& a : args) {
    if (a.find_first_of("*?[") != std::string::npos) {
      const fs::path pattern(a);
      const fs::path dir = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
      const std::string name = pattern.filename().string();
      std::vector<fs::path> matches;
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(dir, ec)) {
        if (entry.is_regular_file() &&
            fnmatch(name.c_str(), entry.path().filename().c_str(), 0) == 0) {
          matches.push_back(entry.path());
        }
      }
      if (ec) throw vsr::IoError("cannot list folder '" + dir.string() + "': " + ec.message());
      if (matches.empty()) throw vsr::IoError("no file matches '" + a + "'");
      std::sort(matches.begin(), matches.end());
      out.insert(out.end(), matches.begin(), matches.end());
    } else if (fs::is_directory(a)) {
      std::vector<fs::path> images;
      for (const auto& entry : fs::directory_iterator(a)) {
        if (entry.is_regular_file() && isImageFile(entry.path())) images.push_back(entry.path());
      }
      if (images.empty()) throw vsr::IoError("folder '" + a + "' holds no image files");
      std::sort(images.begin(), images.end());
      out.insert(out.end(), images.begin(), images.end());
    } else {
      out.emplace_back(a);
    }
  }
  return out;
}

// Frames from files or from one video.
class FrameSource {
 public:
  explicit FrameSource(const std::vector<std::string>& args) {
    if (args.size() == 1 && isVideoFile(args[0])) {
      if (!fs::is_regular_file(args[0]))
        throw vsr::IoError("video '" + args[0] + "' does not exist");
      video_.open(args[0]);
      if (!video_.isOpened()) throw vsr::IoError("cannot open video '" + args[0] + "'");
      videoName_ = args[0];
    } else {
      files_ = expandFrames(args);
    }
  }
  // Next frame as 8-bit grey; false at the end.
  bool next(cv::Mat& grey, std::string& name) {
    if (video_.isOpened()) {
      cv::Mat f;
      if (!video_.read(f) || f.empty()) return false;
      if (f.channels() == 1) {
        grey = f;
      } else {
        cv::cvtColor(f, grey, cv::COLOR_BGR2GRAY);
      }
      name = videoName_ + "#" + std::to_string(index_++);
      return true;
    }
    if (index_ >= files_.size()) return false;
    grey = vsr::imageio::readGrayMat(files_[index_]);
    name = files_[index_].string();
    ++index_;
    return true;
  }
  // What it reads: the frame files (or the video) and the folders they are in.
  void addTo(vsr::report::FileRoles& roles) const {
    if (!videoName_.empty()) roles.inputFiles.emplace_back(videoName_);
    for (const fs::path& f : files_) {
      roles.inputFiles.push_back(f);
      const fs::path folder = f.has_parent_path() ? f.parent_path() : fs::path(".");
      if (roles.inputFolders.empty() || roles.inputFolders.back() != folder) {
        roles.inputFolders.push_back(folder);
      }
    }
  }

 private:
  std::vector<fs::path> files_;
  cv::VideoCapture video_;
  std::string videoName_;
  std::size_t index_ = 0;
};

std::vector<vsr::Point2d> outline(const vsrSignCorrelationTracker& t, vsr::TrackLevel level) {
  return t.getTemplateOutline(level);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Tracks a designated point through image files (or a video) with the "
      "sign-correlation tracker; writes per-frame position, score and state."};
  std::string init;
  std::vector<std::string> frames;
  std::string config;
  std::string preset;
  std::string out;
  std::string overlay;
  bool json = false;
  app.add_option("--init", init, "designated pixel X,Y (column,row) in the first frame")
      ->required();
  app.add_option("frames", frames, "image files, a quoted glob, a folder, or one video file")
      ->required();
  app.add_option("--config", config,
                 "tracker YAML (vsrover/track/tracker_yaml.h; a 'track' "
                 "section or the root map)");
  app.add_option("--preset", preset, "paper or default (applied before --config)");
  app.add_option("--out", out, "CSV of per-frame results (default: stdout)");
  app.add_option("--overlay", overlay, "folder for PNG frames with the template box and cross");
  app.add_flag("--json", json, "print a JSON summary on stdout (the CSV then needs --out)");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-track", [&]() -> int {
    vsr::TrackerOptions options =
        preset.empty() ? vsr::TrackerOptions{} : vsr::TrackerOptions::preset(preset);
    if (!config.empty()) {
      const vsr::config::Node root = vsr::config::loadFile(config);
      vsr::config::read(root.isMap() && root.has("track") ? root.child("track") : root, options);
    }
    const vsr::Point2d start = vsr::app::parsePoint(init);
    if (json && out.empty()) {
      throw vsr::InvalidArgument("--json prints the summary on stdout: give --out for the CSV");
    }
    FrameSource source(frames);
    // Nothing written may replace a frame or the configuration, and the overlays may not go
    // into a folder of frames (a later run would read them as frames).
    vsr::report::FileRoles roles;
    source.addTo(roles);
    roles.inputFiles.emplace_back(config);
    roles.outputFiles.emplace_back(out);
    roles.outputFolders.emplace_back(overlay);
    vsr::report::refuseInputOverwrite(roles);
    std::optional<vsr::report::CsvWriter> csvFile;
    const std::vector<std::string> header{"frame", "file",  "x",     "y",        "score",
                                          "state", "level", "scale", "roll_deg", "micros"};
    if (!out.empty()) csvFile.emplace(out, header);
    if (out.empty()) {
      for (std::size_t i = 0; i < header.size(); ++i) std::cout << (i ? "," : "") << header[i];
      std::cout << "\n";
    }
    auto emit = [&](long frame, const std::string& file, const vsr::TrackResult& r) {
      if (csvFile) {
        csvFile->row(frame, file, r.position.x, r.position.y, r.score, vsr::trackStateName(r.state),
                     vsr::trackLevelName(r.level), r.scale, r.rollDeg, r.micros);
      } else {
        std::printf("%ld,%s,%.3f,%.3f,%.4f,%s,%s,%.4f,%.2f,%.1f\n", frame, file.c_str(),
                    r.position.x, r.position.y, r.score, vsr::trackStateName(r.state).c_str(),
                    vsr::trackLevelName(r.level).c_str(), r.scale, r.rollDeg, r.micros);
      }
    };
    if (!overlay.empty()) fs::create_directories(overlay);
    auto drawOverlay = [&](long frame, const cv::Mat& grey, const vsrSignCorrelationTracker& t) {
      if (overlay.empty()) return;
      vsr::report::Overlay ov(vsr::view(grey));
      const vsr::TrackResult& r = t.getResult();
      const bool seen = r.level != vsr::TrackLevel::kNone;
      const vsr::report::Rgb boxColor =
          seen ? vsr::report::colors::kGreen : vsr::report::colors::kRed;
      ov.polyline(outline(t, vsr::TrackLevel::kCoarse), boxColor, true, 2);
      const auto fov = outline(t, vsr::TrackLevel::kFoveal);
      if (!fov.empty()) ov.polyline(fov, vsr::report::colors::kYellow, true, 1);
      ov.cross(r.position, vsr::report::colors::kRed, 8, 2);
      char text[160];
      std::snprintf(text, sizeof text, "#%ld %s %.3f s%.2f r%.1f", frame,
                    vsr::trackStateName(r.state).c_str(), r.score, r.scale, r.rollDeg);
      ov.text({4, 4}, text, vsr::report::colors::kYellow);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05ld.png", frame);
      ov.save(fs::path(overlay) / name);
    };

    vsrSignCorrelationTracker tracker(options);
    cv::Mat grey;
    std::string name;
    if (!source.next(grey, name)) throw vsr::IoError("no frames to track");
    const vsr::Size size{grey.cols, grey.rows};
    tracker.initTracking(vsr::view(grey), start);
    emit(0, name, tracker.getResult());
    drawOverlay(0, grey, tracker);
    long n = 0;
    long tracked = 0;
    long weak = 0;
    long lost = 0;
    double micros = 0.0;
    double scoreSum = 0.0;
    while (source.next(grey, name)) {
      if (grey.cols != size.width || grey.rows != size.height) {
        throw vsr::SizeError("frame '" + name + "' is " + std::to_string(grey.cols) + "x" +
                             std::to_string(grey.rows) + ", the first frame is " +
                             vsr::toString(size));
      }
      ++n;
      const vsr::TrackResult r = tracker.trackFrame(vsr::view(grey));
      emit(n, name, r);
      drawOverlay(n, grey, tracker);
      micros += r.micros;
      scoreSum += r.score;
      tracked += r.state == vsr::TrackState::kTracking ? 1 : 0;
      weak += r.state == vsr::TrackState::kWeak ? 1 : 0;
      lost += (r.state == vsr::TrackState::kLost || r.state == vsr::TrackState::kSearching) ? 1 : 0;
    }
    if (csvFile) csvFile->close();
    if (json) {
      const vsr::TrackResult& last = tracker.getResult();
      const vsr::DesignationReport& d = tracker.getDesignation();
      nlohmann::json j = {{"frames", n + 1},
                          {"designated", {start.x, start.y}},
                          {"designation",
                           {{"ambiguity", d.ambiguity},
                            {"coarse_strong_fraction", d.coarseStrongFraction},
                            {"foveal_active", d.fovealActive},
                            {"foveal_reason", d.fovealReason},
                            {"foveal_pixel", d.fovealPixel}}},
                          {"tracked", tracked},
                          {"weak", weak},
                          {"lost_or_searching", lost},
                          {"mean_score", n > 0 ? scoreSum / static_cast<double>(n) : 0.0},
                          {"mean_micros_per_frame", n > 0 ? micros / static_cast<double>(n) : 0.0},
                          {"final",
                           {{"x", last.position.x},
                            {"y", last.position.y},
                            {"state", vsr::trackStateName(last.state)},
                            {"scale", last.scale},
                            {"roll_deg", last.rollDeg}}},
                          {"csv", out},
                          {"overlay", overlay}};
      std::cout << j.dump(2) << "\n";
    }
    return vsr::app::kExitOk;
  });
}
