// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-camera: the stereo pair as a DDS device.
//
//   vsr-camera --backend files (--dir DIR | --left GLOB --right GLOB) [--rate 10] [--loop]
//              [--hfov 28] [--vfov 26] [--baseline 0.25]
//   vsr-camera --backend world [--world-namespace sim]
//   common: [--drop-every N] [--delay S] [--domain N] [--namespace NS]
//
// Publishes sensor_msgs/Image (mono8) on camera/left/image_raw and camera/right/image_raw, the
// two images of a pair with the same stamp, and sensor_msgs/CameraInfo (latched) on
// camera/{left,right}/camera_info. `files` replays a captured sequence (a folder of
// NAME_left.png / NAME_right.png, as `vsr-sim render` writes) stamped with the realtime clock;
// `world` republishes vsr-world's rendered pairs (stamped with simulated time). --drop-every
// and --delay are fault drills, also set at run time as the parameters of node `camera`
// (`vsr-dds param camera 'delay: 1.0'`; drop_every, delay, max_queue). A real camera pair is an
// adapter implementing vsr::robot::StereoCamera.
#include <chrono>
#include <memory>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "file_camera.h"

#include "vsrover/transport/camera.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/process.h"
#include "vsrover_app/cli.h"
#include "vsrover_dds_app/device_app.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The stereo camera pair as a DDS device: sensor_msgs/Image on "
      "camera/{left,right}/image_raw, CameraInfo on camera/{left,right}/camera_info."};
  vsr::ddsapp::CommonOptions common;
  vsr::ddsapp::addCommonOptions(app, common);
  std::string backend = "files";
  std::string dir, leftGlob, rightGlob;
  std::string worldNs = "sim";
  double rate = 10.0;
  bool loop = false;
  double hfov = 28.0, vfov = 26.0, baseline = 0.25;
  vsr::transport::CameraServerOptions options;
  app.add_option("--backend", backend, "files (default) or world (vsr-world's cameras)")
      ->check(CLI::IsMember({"files", "world"}));
  app.add_option("--dir", dir, "folder of NAME_left.EXT / NAME_right.EXT pairs");
  app.add_option("--left", leftGlob, "left images, a quoted glob pattern (with --right)");
  app.add_option("--right", rightGlob, "right images, a quoted glob pattern");
  app.add_option("--rate", rate, "frames per second for files (default 10)");
  app.add_flag("--loop", loop, "replay the files forever");
  app.add_option("--hfov", hfov, "horizontal field of view of the files' camera (deg, default 28)");
  app.add_option("--vfov", vfov, "vertical field of view (deg, default 26)");
  app.add_option("--baseline", baseline, "stereo baseline (m, default 0.25)");
  app.add_option("--world-namespace", worldNs, "namespace of vsr-world's devices (default sim)");
  app.add_option("--drop-every", options.dropEvery, "fault drill: drop every Nth frame (0: none)");
  app.add_option("--delay", options.delay, "fault drill: publish each frame this late (s)");
  CLI11_PARSE(app, argc, argv);

  return vsr::app::runMain("vsr-camera", [&]() -> int {
    namespace tr = vsr::transport;
    tr::DomainOptions domain;
    if (!vsr::ddsapp::start("vsr-camera", common, domain)) return 0;
    options.validate();
    tr::Participant participant(domain);
    std::unique_ptr<vsr::robot::StereoCamera> camera;
    vsr::cameraapp::FileStereoCamera* files = nullptr;
    if (backend == "world") {
      auto world =
          std::make_unique<tr::DdsStereoCamera>(participant, tr::DdsStereoCameraOptions{worldNs});
      if (!world->waitForServer(10.0)) {
        throw tr::DdsError("no world camera on namespace '" + worldNs +
                           "' within 10 s (is vsr-world running?)");
      }
      camera = std::move(world);
    } else {
      vsr::cameraapp::FilePairs pairs;
      if (!dir.empty()) {
        pairs = vsr::cameraapp::pairsInFolder(dir);
      } else if (!leftGlob.empty() && !rightGlob.empty()) {
        pairs = vsr::cameraapp::pairsFromGlobs(leftGlob, rightGlob);
      } else {
        throw vsr::InvalidArgument("--backend files needs --dir DIR or --left GLOB --right GLOB");
      }
      const cv::Mat first = vsr::app::loadGray(pairs.front().first);
      const vsr::robot::CameraModel model =
          vsr::cameraapp::modelFromFov(first.cols, first.rows, hfov, vfov, baseline);
      auto f =
          std::make_unique<vsr::cameraapp::FileStereoCamera>(std::move(pairs), model, rate, loop);
      files = f.get();
      camera = std::move(f);
    }
    const vsr::robot::CameraModel model = camera->model();
    tr::CameraServer server(participant, model, options, common.ns);
    spdlog::info(
        "camera ready ({} backend): {}x{}, px {:.1f}, baseline {} m{}{}", backend, model.width,
        model.height, model.px, model.baseline,
        options.dropEvery > 0 ? ", dropping every " + std::to_string(options.dropEvery) + "th frame"
                              : "",
        options.delay > 0 ? ", delaying frames by " + std::to_string(options.delay) + " s" : "");
    tr::ParameterServer params(
        participant, common.ns, "camera",
        [&](const vsr::config::Node& root) {
          tr::CameraServerOptions next = server.options();
          tr::readCameraRuntimeParameters(root, next);
          server.setDrills(next);
          spdlog::info("fault drills: drop_every {}, delay {} s", next.dropEvery, next.delay);
          return tr::toYaml(server.options());
        },
        tr::toYaml(server.options()), vsr::ddsapp::logEvents());
    vsr::robot::StereoFrame frame;
    std::uint64_t lastReport = 0;
    while (!tr::stopRequested()) {
      params.process();
      const double wait = std::min(0.05, server.process());
      if (files != nullptr && files->finished()) {
        const double next = server.process();
        if (next >= 1.0) break;  // queue drained
        std::this_thread::sleep_for(std::chrono::duration<double>(std::min(next, 0.05)));
        continue;
      }
      if (camera->grab(frame, wait)) server.publish(frame);
      server.process();
      if (server.published() >= lastReport + 100) {
        lastReport = server.published();
        spdlog::info("{} frames published, {} dropped", server.published(), server.dropped());
      }
    }
    spdlog::info("{} frames published, {} dropped", server.published(), server.dropped());
    return 0;
  });
}
