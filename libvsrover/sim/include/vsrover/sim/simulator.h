// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The simulator: a World, the rover on it, the stereo head, and time.
///
/// \code
///   vsr::sim::Simulator sim(vsr::sim::loadScenario("data/scenarios/ledge_8m.yaml"));
///   vsr::sim::StereoFrame frame;
///   while (...) {
///     sim.renderStereo(frame);            // left/right images + ground truth of this instant
///     ... track, decide ...
///     sim.setDriveCommand(0.07, 0.0);     // m/s, rad/s (effective after the drive latency)
///     sim.setHeadAngles(pan, tilt);       // rad (or setHeadRates)
///     sim.step(0.1);                      // seconds
///   }
/// \endcode
///
/// Deterministic: the same scenario (seed) and the same command sequence give the same images,
/// bit for bit, whichever span kernel renders them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "vsrover/core/image.h"
#include "vsrover/sim/camera.h"
#include "vsrover/sim/renderer.h"
#include "vsrover/sim/rover.h"
#include "vsrover/sim/world.h"

namespace vsr::sim {

/// The stereo pair on the head.
struct StereoOptions {
  int width = 640;         ///< Image columns (8 .. 8192). Default 640.
  int height = 480;        ///< Image rows. Default 480.
  double hfovDeg = 28.0;   ///< Horizontal field of view (deg). Default 28 (the paper's cameras).
  double vfovDeg = 26.0;   ///< Vertical field of view (deg). Default 26.
  double baseline = 0.25;  ///< Distance between the optical centres (m, > 0). Default 0.25.
  double forwardOffset = 0.05;  ///< Optical centres ahead of the tilt axis (m). Default 0.05.
  double upOffset = 0.0;        ///< Optical centres above the tilt axis (m). Default 0.
  double noiseSigma = 1.5;      ///< Sensor noise, grey levels (0 .. 50). Default 1.5.
  /// Right camera rotated about its optical axis relative to the left (deg, -10 .. 10). Default 0.
  double rightRollDeg = 0.0;
  /// Right camera rotated about its x axis (deg, -10 .. 10): a far point appears about
  /// py * tan(angle) pixels lower in the right image. Default 0.
  double rightVerticalDeg = 0.0;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// Geometry of the stereo pair: intrinsics and the cameras' poses on the head.
class StereoRig {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit StereoRig(const StereoOptions& options = {});
  [[nodiscard]] const StereoOptions& options() const { return options_; }
  /// Intrinsics of both cameras.
  [[nodiscard]] const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  /// Pose of the left / right camera in the head frame (head <- camera).
  [[nodiscard]] const vpHomogeneousMatrix& hMcLeft() const { return hMcLeft_; }
  [[nodiscard]] const vpHomogeneousMatrix& hMcRight() const { return hMcRight_; }

 private:
  StereoOptions options_;
  CameraIntrinsics intrinsics_;
  vpHomogeneousMatrix hMcLeft_;
  vpHomogeneousMatrix hMcRight_;
};

/// Per-frame lighting of the images (the sensor side; the sun is in SceneLight).
///
/// At time t (s), frame n: gain_left = gain * (1 + gainDriftPerMin * t / 60) * (1 + j_n),
/// j_n ~ N(0, gainJitter); offset = offset + offsetDriftPerMin * t / 60; the right camera has
/// gain_left * rightGain and offset + rightOffset.
struct LightingOptions {
  double gain = 1.0;             ///< Base gain (0 .. 4). Default 1.
  double offset = 0.0;           ///< Base offset, grey levels (-128 .. 128). Default 0.
  double gainDriftPerMin = 0.0;  ///< Relative gain change per minute (-1 .. 1). Default 0.
  double offsetDriftPerMin =
      0.0;                  ///< Offset change per minute, grey levels (-100 .. 100). Default 0.
  double gainJitter = 0.0;  ///< Standard deviation of the per-frame relative gain noise (0 .. 0.5).
  double rightGain = 1.0;   ///< Right camera gain relative to the left (0.5 .. 2). Default 1.
  double rightOffset = 0.0;  ///< Right camera offset relative to the left (-64 .. 64). Default 0.

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// Where the rover and its head start.
struct StartPose {
  double x = 0.0;       ///< World x of the body origin (m).
  double y = 0.0;       ///< World y (m).
  double yawDeg = 0.0;  ///< Heading (deg).
  double panDeg = 0.0;  ///< Head angles (deg) when not fixating the target.
  double tiltDeg = -10.0;
  /// Start with the head pointed so the designated point is at the centre of the left image
  /// (what the operator's click does). Default true.
  bool fixateTarget = true;
};

/// Everything about the rover and sensors (the world is separate).
struct SimulatorOptions {
  DriveOptions drive;
  PanTiltOptions head;
  StereoOptions cameras;
  LightingOptions lighting;
  RenderOptions render;
  StartPose start;

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// The designated feature point: a point on the front surface of a feature.
struct TargetSpec {
  std::string feature;  ///< Feature name.
  double y = 0.0;       ///< Lateral position on the front face (feature-local y, m).
  double z = 0.5;       ///< Height on the front face (feature-local z, m).
};

/// Ground truth of the target in one camera.
struct CameraTruth {
  Point2d pixel;         ///< True pixel (full resolution) of the designated point.
  double depth = 0.0;    ///< Z of the point in the camera frame (m).
  bool inFront = false;  ///< depth > 0.
  bool inImage = false;  ///< The pixel lies inside the image.
  /// Whether the rendered image shows the point (not hidden behind something); set by
  /// Simulator::renderStereo(), empty from Simulator::truth().
  std::optional<bool> visible;
};

/// Ground truth of one instant.
struct Truth {
  double time = 0.0;     ///< Simulated time (s).
  ChassisState chassis;  ///< Body pose and chassis angles.
  double pan = 0.0;      ///< Actual head angles (rad, on the encoder steps).
  double tilt = 0.0;
  double panRate = 0.0;  ///< Head rates over the last step (rad/s).
  double tiltRate = 0.0;
  double rollRate = 0.0;   ///< Chassis attitude rates over the last step (rad/s): what an
  double pitchRate = 0.0;  ///< attitude sensor (inclinometers, gyros) would measure.
  double yawRate = 0.0;
  DriveStatus drive;                                 ///< Base command and motion.
  PanTiltStatus head;                                ///< Head command status.
  double odometer = 0.0;                             ///< Distance driven (m).
  vpHomogeneousMatrix wMb;                           ///< Body pose (world <- body).
  vpHomogeneousMatrix wMh;                           ///< Head pose.
  vpHomogeneousMatrix wMcLeft;                       ///< Left camera pose.
  vpHomogeneousMatrix wMcRight;                      ///< Right camera pose.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< Designated point, world (m).
  CameraTruth left;                                  ///< Target in the left image.
  CameraTruth right;                                 ///< Target in the right image.
  double range = 0.0;  ///< Distance from the midpoint of the optical centres to the target (m).
  double groundDistance = 0.0;  ///< Horizontal distance from the body origin to the target (m).
  double disparity = 0.0;       ///< left.pixel.x - right.pixel.x (px).
  double gainLeft = 1.0;        ///< Sensor gain and offset of the frame (renderStereo only).
  double gainRight = 1.0;
  double offsetLeft = 0.0;
  double offsetRight = 0.0;
};

/// A rendered stereo pair and the truth of its instant.
struct StereoFrame {
  std::uint64_t index = 0;  ///< Frame number (0, 1, 2, ...).
  GrayImage left;
  GrayImage right;
  Truth truth;
};

struct Scenario;

/// Head angles (pan, tilt in rad) that put world point \p p at the centre of the left image
/// for body pose \p wMb, found by fixed-point iteration from (\p pan0, \p tilt0); the cameras'
/// offsets from the pan and tilt axes are taken into account. The result may lie outside the
/// head's range.
std::pair<double, double> centreAngles(const vpHomogeneousMatrix& wMb, const PanTiltUnit& head,
                                       const StereoRig& rig, const Eigen::Vector3d& p,
                                       double pan0 = 0.0, double tilt0 = 0.0);

/// The simulator. Not thread-safe; copy-free (holds the world and the renderer).
class Simulator {
 public:
  /// Builds the world of \p scenario and places the rover.
  /// \throws vsr::InvalidArgument, vsr::ConfigError, vsr::IoError (textures) as the parts do.
  explicit Simulator(const Scenario& scenario);
  /// Builds from parts. \p path finds texture files.
  Simulator(const WorldSpec& world, const SimulatorOptions& options, const TargetSpec& target,
            const DataPath& path, std::uint64_t seed);
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  // Commands (effective after the latencies).
  /// Forward speed (m/s) and turn rate (rad/s, counter-clockwise) of the base.
  void setDriveCommand(double v, double w);
  /// Absolute head angles (rad).
  void setHeadAngles(double pan, double tilt);
  /// Head rates (rad/s).
  void setHeadRates(double panRate, double tiltRate);

  /// Advances time by \p dt seconds (> 0, at most 60).
  void step(double dt);
  [[nodiscard]] double time() const;

  /// Renders both cameras at the current instant into \p frame (reusing its buffers).
  void renderStereo(StereoFrame& frame);
  [[nodiscard]] StereoFrame renderStereo();
  /// Ground truth now (no rendering, so CameraTruth::visible is empty).
  [[nodiscard]] Truth truth() const;

  // Set-up helpers (not commands: they act at once).
  /// Head angles that put world point \p p at the centre of the left image, from the current
  /// body pose (rad; may lie outside the head's range).
  [[nodiscard]] std::pair<double, double> headAnglesFor(const Eigen::Vector3d& p) const;
  /// Moves the head at once so \p p is centred in the left image (clipped to the range).
  void pointHeadAt(const Eigen::Vector3d& p);
  /// Moves the rover at once to (x, y, yaw) on the ground, at rest.
  void placeRover(double x, double y, double yaw);

  [[nodiscard]] World& world();
  [[nodiscard]] const World& world() const;
  [[nodiscard]] const SkidSteerBase& base() const;
  [[nodiscard]] const PanTiltUnit& head() const;
  [[nodiscard]] const StereoRig& rig() const;
  [[nodiscard]] const SimulatorOptions& options() const;
  [[nodiscard]] Renderer& renderer();
  /// The designated point (world) and the index of its feature.
  [[nodiscard]] const Eigen::Vector3d& target() const;
  [[nodiscard]] int targetFeature() const;
  /// Poses of the cameras now (world <- camera).
  [[nodiscard]] vpHomogeneousMatrix wMcLeft() const;
  [[nodiscard]] vpHomogeneousMatrix wMcRight() const;
  /// Radiance and depth of the last renderStereo() call (0 = left, 1 = right).
  [[nodiscard]] const RenderTarget& lastRender(int camera) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsr::sim
