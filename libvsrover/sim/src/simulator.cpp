// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "random.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"
#include "vsrover/sim/scenario.h"

namespace vsr::sim {
namespace {

void inRange(double v, double lo, double hi, const char* name) {
  if (!(v >= lo && v <= hi)) {
    throw InvalidArgument(std::string(name) + " " + formatNumber(v) + " must be in [" +
                          formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
}

Eigen::Vector3d apply(const vpHomogeneousMatrix& m, const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  for (unsigned r = 0; r < 3; ++r)
    q[r] = m[r][0] * p.x() + m[r][1] * p.y() + m[r][2] * p.z() + m[r][3];
  return q;
}

Eigen::Vector3d origin(const vpHomogeneousMatrix& m) {
  return Eigen::Vector3d(m[0][3], m[1][3], m[2][3]);
}

vpHomogeneousMatrix fromEigen(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  vpHomogeneousMatrix out;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c) out[r][c] = R(r, c);
    out[r][3] = t[r];
  }
  return out;
}

}  // namespace

void StereoOptions::validate() const {
  (void)CameraIntrinsics::fromFov(width, height, hfovDeg, vfovDeg);  // size and fov checks
  if (!(baseline > 0.0 && baseline <= 5.0))
    throw InvalidArgument("camera baseline " + formatNumber(baseline) + " m must be in (0, 5]");
  inRange(forwardOffset, -1.0, 1.0, "camera forward_offset");
  inRange(upOffset, -1.0, 1.0, "camera up_offset");
  inRange(noiseSigma, 0.0, 50.0, "camera noise_sigma");
  inRange(rightRollDeg, -10.0, 10.0, "camera right_roll_deg");
  inRange(rightVerticalDeg, -10.0, 10.0, "camera right_vertical_deg");
}

StereoRig::StereoRig(const StereoOptions& options) : options_(options) {
  options_.validate();
  intrinsics_ = CameraIntrinsics::fromFov(options_.width, options_.height, options_.hfovDeg,
                                          options_.vfovDeg);
  // Camera axes in the head frame: x = -y_head (right), y = -z_head (down), z = x_head.
  Eigen::Matrix3d hRc;
  hRc << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const double b = options_.baseline / 2;
  hMcLeft_ = fromEigen(hRc, Eigen::Vector3d(options_.forwardOffset, b, options_.upOffset));
  const Eigen::Matrix3d mis =
      (Eigen::AngleAxisd(options_.rightVerticalDeg * kRadPerDeg, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(options_.rightRollDeg * kRadPerDeg, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  hMcRight_ = fromEigen(hRc * mis, Eigen::Vector3d(options_.forwardOffset, -b, options_.upOffset));
}

void LightingOptions::validate() const {
  inRange(gain, 0.0, 4.0, "lighting gain");
  inRange(offset, -128.0, 128.0, "lighting offset");
  inRange(gainDriftPerMin, -1.0, 1.0, "lighting gain_drift_per_min");
  inRange(offsetDriftPerMin, -100.0, 100.0, "lighting offset_drift_per_min");
  inRange(gainJitter, 0.0, 0.5, "lighting gain_jitter");
  inRange(rightGain, 0.5, 2.0, "lighting right_gain");
  inRange(rightOffset, -64.0, 64.0, "lighting right_offset");
}

void SimulatorOptions::validate() const {
  drive.validate();
  head.validate();
  cameras.validate();
  lighting.validate();
  render.validate();
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.yawDeg) ||
      !std::isfinite(start.panDeg) || !std::isfinite(start.tiltDeg)) {
    throw InvalidArgument("start pose must be finite");
  }
}

struct Simulator::Impl {
  SimulatorOptions options;
  std::uint64_t seed = 1;
  World world;
  StereoRig rig;
  SkidSteerBase base;
  PanTiltUnit head;
  Renderer renderer;
  TargetSpec targetSpec;
  int targetFeature = -1;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double time = 0.0;
  std::uint64_t frames = 0;
  double rollRate = 0.0;
  double pitchRate = 0.0;
  double yawRate = 0.0;
  RenderTarget views[2];

  Impl(const WorldSpec& w, const SimulatorOptions& o, const TargetSpec& t, const DataPath& path,
       std::uint64_t s)
      : options((o.validate(), o)),
        seed(s),
        world(w, path, s),
        rig(o.cameras),
        base(o.drive, world.terrain(), o.start.x, o.start.y, o.start.yawDeg * kRadPerDeg),
        head(o.head, o.start.panDeg * kRadPerDeg, o.start.tiltDeg * kRadPerDeg),
        renderer(world, o.render),
        targetSpec(t) {
    targetFeature = world.featureIndex(t.feature);
    if (targetFeature < 0) {
      std::string names;
      for (const Feature& f : world.features()) names += (names.empty() ? "" : ", ") + f.name();
      throw InvalidArgument("target feature '" + t.feature +
                            "' is not a feature of the world (features: " +
                            (names.empty() ? std::string("none") : names) + ")");
    }
    const Feature& f = world.features()[static_cast<std::size_t>(targetFeature)];
    const std::optional<Eigen::Vector3d> p = f.frontSurfacePoint(t.y, t.z);
    if (!p) {
      throw InvalidArgument("target point (y " + formatNumber(t.y) + ", z " + formatNumber(t.z) +
                            ") is not on the front of feature '" + t.feature + "'");
    }
    target = *p;
  }

  [[nodiscard]] vpHomogeneousMatrix wMh() const { return base.chassis().wMb() * head.bMh(); }
};

Simulator::Simulator(const Scenario& s) : Simulator(s.world, s.sim, s.target, s.dataPath, s.seed) {}

Simulator::Simulator(const WorldSpec& world, const SimulatorOptions& options,
                     const TargetSpec& target, const DataPath& path, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(world, options, target, path, seed)) {
  if (options.start.fixateTarget) pointHeadAt(impl_->target);
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

void Simulator::setDriveCommand(double v, double w) {
  impl_->base.command(impl_->time, v, w);
}

void Simulator::setHeadAngles(double pan, double tilt) {
  impl_->head.command(impl_->time, PanTiltCommand{PanTiltCommand::Mode::kPosition, pan, tilt});
}

void Simulator::setHeadRates(double panRate, double tiltRate) {
  impl_->head.command(impl_->time, PanTiltCommand{PanTiltCommand::Mode::kRate, panRate, tiltRate});
}

void Simulator::step(double dt) {
  if (!(dt > 0.0 && dt <= 60.0))
    throw InvalidArgument("simulation step " + formatNumber(dt) + " s must be in (0, 60]");
  const ChassisState before = impl_->base.chassis();
  impl_->base.step(impl_->time, dt);
  impl_->head.step(impl_->time, dt);
  impl_->time += dt;
  const ChassisState& after = impl_->base.chassis();
  impl_->rollRate = (after.roll - before.roll) / dt;
  impl_->pitchRate = (after.pitch - before.pitch) / dt;
  impl_->yawRate = std::remainder(after.yaw - before.yaw, 2.0 * std::numbers::pi) / dt;
}

double Simulator::time() const {
  return impl_->time;
}

Truth Simulator::truth() const {
  const Impl& m = *impl_;
  Truth t;
  t.time = m.time;
  t.chassis = m.base.chassis();
  t.pan = m.head.pan();
  t.tilt = m.head.tilt();
  t.panRate = m.head.panRate();
  t.tiltRate = m.head.tiltRate();
  t.rollRate = m.rollRate;
  t.pitchRate = m.pitchRate;
  t.yawRate = m.yawRate;
  t.drive = m.base.status();
  t.head = m.head.status();
  t.odometer = m.base.odometer();
  t.wMb = t.chassis.wMb();
  t.wMh = t.wMb * m.head.bMh();
  t.wMcLeft = t.wMh * m.rig.hMcLeft();
  t.wMcRight = t.wMh * m.rig.hMcRight();
  t.target = m.target;
  const CameraIntrinsics& cam = m.rig.intrinsics();
  const auto camTruth = [&](const vpHomogeneousMatrix& wMc) {
    CameraTruth ct;
    const Eigen::Vector3d p = apply(wMc.inverse(), m.target);
    ct.depth = p.z();
    ct.inFront = p.z() > 0.0;
    if (ct.inFront) {
      ct.pixel = *cam.project(p);
      ct.inImage = cam.inImage(ct.pixel);
    }
    return ct;
  };
  t.left = camTruth(t.wMcLeft);
  t.right = camTruth(t.wMcRight);
  const Eigen::Vector3d mid = (origin(t.wMcLeft) + origin(t.wMcRight)) / 2;
  t.range = (m.target - mid).norm();
  t.groundDistance = std::hypot(m.target.x() - t.chassis.x, m.target.y() - t.chassis.y);
  t.disparity = t.left.pixel.x - t.right.pixel.x;
  return t;
}

void Simulator::renderStereo(StereoFrame& frame) {
  Impl& m = *impl_;
  frame.truth = truth();
  frame.index = m.frames++;
  const LightingOptions& L = m.options.lighting;
  detail::Rng rng(detail::hashSeed(m.seed, 0xF0000000ULL + frame.index));
  const double drift = 1.0 + L.gainDriftPerMin * m.time / 60.0;
  const double jitter = L.gainJitter > 0.0 ? 1.0 + L.gainJitter * rng.normal() : 1.0;
  const double gain = std::max(0.0, L.gain * drift * jitter);
  const double offset = L.offset + L.offsetDriftPerMin * m.time / 60.0;
  frame.truth.gainLeft = gain;
  frame.truth.gainRight = gain * L.rightGain;
  frame.truth.offsetLeft = offset;
  frame.truth.offsetRight = offset + L.rightOffset;
  const CameraIntrinsics& cam = m.rig.intrinsics();
  const vpHomogeneousMatrix* poses[2] = {&frame.truth.wMcLeft, &frame.truth.wMcRight};
  GrayImage* images[2] = {&frame.left, &frame.right};
  CameraTruth* truths[2] = {&frame.truth.left, &frame.truth.right};
  for (int c = 0; c < 2; ++c) {
    m.renderer.render(poses[c]->inverse(), cam, m.views[c]);
    exposeImage(
        m.views[c].radiance(), c == 0 ? frame.truth.gainLeft : frame.truth.gainRight,
        c == 0 ? frame.truth.offsetLeft : frame.truth.offsetRight, m.options.cameras.noiseSigma,
        detail::hashSeed(m.seed, 2 * frame.index + static_cast<std::uint64_t>(c) + 17), *images[c]);
    CameraTruth& ct = *truths[c];
    if (ct.inFront && ct.inImage) {
      const int x = std::clamp(static_cast<int>(std::lround(ct.pixel.x)), 0, cam.width - 1);
      const int y = std::clamp(static_cast<int>(std::lround(ct.pixel.y)), 0, cam.height - 1);
      const double z = m.views[c].depth(x, y);
      ct.visible = z >= ct.depth * 0.97 - 0.05;
    } else {
      ct.visible = false;
    }
  }
}

StereoFrame Simulator::renderStereo() {
  StereoFrame f;
  renderStereo(f);
  return f;
}

std::pair<double, double> centreAngles(const vpHomogeneousMatrix& wMb, const PanTiltUnit& head,
                                       const StereoRig& rig, const Eigen::Vector3d& p, double pan0,
                                       double tilt0) {
  double pan = pan0;
  double tilt = tilt0;
  for (int it = 0; it < 50; ++it) {
    const vpHomogeneousMatrix wMc = wMb * head.bMh(pan, tilt) * rig.hMcLeft();
    const Eigen::Vector3d q = apply(wMc.inverse(), p);
    const double dp = std::atan2(q.x(), q.z());
    const double dt = std::atan2(q.y(), std::hypot(q.x(), q.z()));
    pan = std::remainder(pan - dp, 2.0 * std::numbers::pi);
    tilt -= dt;
    if (std::abs(dp) < 1e-10 && std::abs(dt) < 1e-10) break;
  }
  return {pan, tilt};
}

std::pair<double, double> Simulator::headAnglesFor(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  return centreAngles(m.base.chassis().wMb(), m.head, m.rig, p, m.head.pan(), m.head.tilt());
}

void Simulator::pointHeadAt(const Eigen::Vector3d& p) {
  const auto [pan, tilt] = headAnglesFor(p);
  impl_->head.place(pan, tilt);
}

void Simulator::placeRover(double x, double y, double yaw) {
  impl_->base.place(x, y, yaw);
  impl_->rollRate = 0.0;
  impl_->pitchRate = 0.0;
  impl_->yawRate = 0.0;
}

World& Simulator::world() {
  return impl_->world;
}
const World& Simulator::world() const {
  return impl_->world;
}
const SkidSteerBase& Simulator::base() const {
  return impl_->base;
}
const PanTiltUnit& Simulator::head() const {
  return impl_->head;
}
const StereoRig& Simulator::rig() const {
  return impl_->rig;
}
const SimulatorOptions& Simulator::options() const {
  return impl_->options;
}
Renderer& Simulator::renderer() {
  return impl_->renderer;
}
const Eigen::Vector3d& Simulator::target() const {
  return impl_->target;
}
int Simulator::targetFeature() const {
  return impl_->targetFeature;
}
vpHomogeneousMatrix Simulator::wMcLeft() const {
  return impl_->wMh() * impl_->rig.hMcLeft();
}
vpHomogeneousMatrix Simulator::wMcRight() const {
  return impl_->wMh() * impl_->rig.hMcRight();
}

const RenderTarget& Simulator::lastRender(int camera) const {
  if (camera != 0 && camera != 1)
    throw InvalidArgument("camera " + std::to_string(camera) + " must be 0 or 1");
  return impl_->views[camera];
}

}  // namespace vsr::sim
