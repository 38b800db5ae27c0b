// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/sim_calibration.h"

#include <random>
#include <string>
#include <system_error>

#include "vsrover/sim/capture.h"
#include "vsrover/stereo/capture_set.h"

namespace vsr::simrover {
namespace {

// The capture images' folder: emptied on entry, removed on exit (also when calibrate() throws),
// so repeated calibrations never read a previous capture's images.
class ScratchDir {
 public:
  explicit ScratchDir(const std::filesystem::path& path) : path_(path.empty() ? fresh() : path) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  // Random, so calibrations in parallel (vsr-sim batch, tests) never share a folder.
  static std::filesystem::path fresh() {
    std::random_device rd;
    return std::filesystem::temp_directory_path() /
           ("vsr-calib-" + std::to_string(rd()) + "-" + std::to_string(rd()));
  }
  std::filesystem::path path_;
};

}  // namespace

CalibrationResult calibrateSimCameras(const sim::SimulatorOptions& cameras, const DataPath& data,
                                      const RangeCorrelatorOptions& correlator, std::uint64_t seed,
                                      const std::filesystem::path& scratch) {
  const ScratchDir dir(scratch);
  sim::CaptureOptions capture;
  capture.maxOffsetPixels = 0.0;  // target points at the centre: the 128x120 window fits the board
  capture.seed = seed;
  sim::writeCaptureSet(dir.path(), capture, cameras, data);
  CalibrationOptions o;
  o.correlator = correlator;
  return calibrate(loadCaptureSet(dir.path()), o);
}

}  // namespace vsr::simrover
