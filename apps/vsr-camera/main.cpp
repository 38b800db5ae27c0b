// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-camera: the stereo pair as a DDS device.
//
//   vsr-camera --backend files (--dir DIR | --left GLOB --right GLOB) [--rate 10] [--loop]
//              [--hfov 28] [--vfov 26] [--baseline 0.25]
//   vsr-camera --backend world [--world-namespace sim] [--world-timeout S]
//   common: [--drop-every N] [--delay S] [--domain N] [--namespace NS]
//
// Publishes sensor_msgs/Image (mono8) on camera/left/image_raw and camera/right/image_raw, the
// two images of a pair with the same stamp, and sensor_msgs/CameraInfo (latched) on
// camera/{left,right}/camera_info. `files` replays a captured sequence (a folder of
// NAME_left.png / NAME_right.png, as `vsr-sim render` writes) stamped with the realtime clock;
// `world` republishes vsr-world's rendered pairs (stamped with simulated time; without an
// answer from vsr-world within --world-timeout the program exits with an error). --drop-every
// and --delay are fault drills, also set at run time as the parameters of node `camera`
// (`vsr-dds param camera 'delay: 1.0'`; drop_every, delay, max_queue). A real camera pair is an
// adapter implementing vsr::robot::StereoCamera (libvsrover/devices).
#include <memory>
#include <string>
#include <utility>

#include "vsrover/core/error.h"
#include "vsrover/devices/file_camera.h"
#include "vsrover/imageio/image_file.h"
#include "vsrover/transport/device_program.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The stereo camera pair as a DDS device: sensor_msgs/Image on "
      "camera/{left,right}/image_raw, CameraInfo on camera/{left,right}/camera_info."};
  vsr::transport::ProgramOptions program;
  vsr::app::addProgramOptions(app, program);
  std::string backend = "files";
  std::string dir, leftGlob, rightGlob;
  vsr::transport::WorldBackendOptions world;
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
  vsr::app::addWorldOptions(app, world);
  app.add_option("--drop-every", options.dropEvery, "fault drill: drop every Nth frame (0: none)");
  app.add_option("--delay", options.delay, "fault drill: publish each frame this late (s)");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-camera", [&]() -> int {
    const auto device = vsr::transport::DeviceProgram::start("vsr-camera", program);
    if (!device) return 0;  // --print-dds-config
    options.validate();
    std::unique_ptr<vsr::robot::StereoCamera> camera;
    vsr::devices::FileStereoCamera* files = nullptr;
    if (backend == "world") {
      camera = device->worldCamera(world);
    } else {
      vsr::devices::FilePairs pairs;
      if (!dir.empty()) {
        pairs = vsr::devices::pairsInFolder(dir);
      } else if (!leftGlob.empty() && !rightGlob.empty()) {
        pairs = vsr::devices::pairsFromGlobs(leftGlob, rightGlob);
      } else {
        throw vsr::InvalidArgument("--backend files needs --dir DIR or --left GLOB --right GLOB");
      }
      const vsr::GrayImage first = vsr::imageio::readGrayImage(pairs.front().first);
      const vsr::robot::CameraModel model =
          vsr::devices::modelFromFov(first.width(), first.height(), hfov, vfov, baseline);
      auto f =
          std::make_unique<vsr::devices::FileStereoCamera>(std::move(pairs), model, rate, loop);
      files = f.get();
      camera = std::move(f);
    }
    device->serve(*camera, options, backend, [&] { return files != nullptr && files->finished(); });
    return 0;
  });
}
