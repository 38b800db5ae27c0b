// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/servo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <visp3/core/vpCameraParameters.h>

#include "option_checks.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/numbers.h"
#include "vsrover/track/sign_correlation_tracker.h"

namespace vsr::control {
namespace {

bool isTracked(TrackState s) {
  return s == TrackState::kTracking || s == TrackState::kWeak;
}
bool isLost(TrackState s) {
  return s == TrackState::kLost || s == TrackState::kSearching;
}

}  // namespace

TrackerOptions ServoOptions::servoTracker() {
  TrackerOptions t;
  t.scale.maxScale = 40.0;
  t.refresh.anchorWeight = 0.7;
  return t;
}

ServoOptions ServoOptions::paper() {
  ServoOptions o;
  o.track = TrackerOptions::paper();
  o.range = RangeCorrelatorOptions{};
  o.gaze = GazeOptions::paper();
  o.drive = DriveLawOptions::paper();
  o.period = 0.5;
  o.motionHints = false;
  o.rollFromAttitude = false;
  o.scaleFromRange = false;
  return o;
}

ServoOptions ServoOptions::preset(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "default") return ServoOptions{};
  throw InvalidArgument("unknown controller preset '" + name + "' (expected paper or default)");
}

void ServoOptions::validate() const {
  track.validate();
  range.validate();
  gaze.validate();
  drive.validate();
  supervisor.validate();
  limits.validate();
  head.validate();
  detail::inRange("servo", "period", period, 0.01, 10.0);
  detail::atLeast("servo", "max_dropped_frames", maxDroppedFrames, 1);
  detail::inRange("servo", "grab_timeout", grabTimeout, 1e-3, 60.0);
  detail::inRange("servo", "scale_hint_max_rel_sigma", scaleHintMaxRelSigma, 0.0, 1.0);
  detail::inRange("servo", "feed_forward_lead", feedForwardLead, 0.0, 1.0);
}

struct VisualServo::Impl {
  Impl(const robot::Devices& d, const StereoCalibration& c, const ServoOptions& o)
      : devices(d),
        calibration(c),
        options(o),
        camera(checked(d).camera->model()),
        tracker(o.track),
        correlator(calibrated(o.range, c, camera)),
        gaze(o.gaze, o.head, camera),
        law(o.drive),
        keeper(o.drive),
        supervisor(o.supervisor),
        limiter(o.limits) {
    tracker.setCameraParameters(vpCameraParameters(camera.px, camera.py, camera.u0, camera.v0));
  }

  static const robot::Devices& checked(const robot::Devices& d) {
    std::string missing;
    if (d.clock == nullptr) missing += " clock";
    if (d.camera == nullptr) missing += " camera";
    if (d.head == nullptr) missing += " head";
    if (d.base == nullptr) missing += " base";
    if (!missing.empty()) throw InvalidArgument("VisualServo: missing devices:" + missing);
    return d;
  }

  static RangeCorrelatorOptions calibrated(RangeCorrelatorOptions o, const StereoCalibration& c,
                                           const robot::CameraModel& cam) {
    o.validate();
    c.apply(o, Size{cam.width, cam.height});
    return o;
  }

  bool grab() {
    robot::StereoFrame f;
    if (!devices.camera->grab(f, options.grabTimeout)) return false;
    frame = std::move(f);
    haveFrame = true;
    return true;
  }

  std::optional<robot::Attitude> attitude() const {
    return devices.attitude != nullptr ? devices.attitude->attitude() : std::nullopt;
  }

  // Bearing of the feature from the heading (rad): azimuth of its ray in the body frame.
  double bearingOf(Point2d p, const robot::HeadState& h) const {
    return anglesToBring(options.head, camera, p.x, p.y, camera.u0, camera.v0, h.pan, h.tilt).first;
  }

  // A stereo range at the left-image point p of the current frame.
  struct Ranged {
    bool valid = false;
    std::string status;
    double disparity = kNaN;
    RangeEstimate estimate;
  };
  Ranged rangeAt(Point2d p) {
    Ranged r;
    correlator.setImages(view(frame.left), view(frame.right));
    const DisparityMeasurement m = correlator.measure(p);
    if (!m.valid) {
      r.status = disparityStatusName(m.status) + ": " + m.reason;
      return r;
    }
    r.disparity = m.disparity;
    r.estimate = calibration.range(m.disparity);
    if (!r.estimate.valid) {
      r.status = rangeStatusName(r.estimate.status) + ": " + r.estimate.reason;
      return r;
    }
    r.valid = true;
    return r;
  }

  double elevationOf(Point2d p, const robot::HeadState& h,
                     const std::optional<robot::Attitude>& att) const {
    return lineOfSightElevation(options.head, camera, p.x, p.y, h.pan, h.tilt,
                                att ? att->roll : 0.0, att ? att->pitch : 0.0);
  }

  void stopBase() {
    devices.base->stop();
    limiter.baseStopped();
    record.baseStopped = true;
  }

  const CycleRecord& runCycle();

  robot::Devices devices;
  StereoCalibration calibration;
  ServoOptions options;
  robot::CameraModel camera;
  vsrSignCorrelationTracker tracker;
  RangeCorrelator correlator;
  GazeController gaze;
  DriveLaw law;
  RangeKeeper keeper;
  Supervisor supervisor;
  CommandLimiter limiter;

  robot::StereoFrame frame;
  bool haveFrame = false;
  long cycles = 0;
  int dropped = 0;
  CycleRecord record;

  // Previous frame's state (motion hints).
  bool havePrev = false;
  double prevTime = 0.0;
  robot::HeadState prevHead;
  robot::BaseState prevBase;
  std::optional<robot::Attitude> prevAttitude;
  double prevYaw = 0.0;  // integrated yaw of the base (rad), for the hints

  double roll0 = 0.0;  // image roll at designation (deg)
  double range0 = kNaN;
  bool designated = false;

  // Progress toward the feature since designation (distance driven projected on the line of
  // sight) and the designation range estimated from every measurement (Z0 = R + progress).
  double progress = 0.0;
  double z0Sum = 0.0;
  double z0Weight = 0.0;

  void noteRange(double range, double sigma) {
    const double s = std::max(sigma, 1e-3 * range);
    z0Sum += (range + progress) / (s * s);
    z0Weight += 1.0 / (s * s);
  }
  // The scale hint for the current range (or none while the range is too uncertain).
  void scaleHint(double range, double sigma) {
    if (!options.scaleFromRange) return;
    if (z0Weight > 0.0 && std::isfinite(range) && range > 0.0 && std::isfinite(sigma) &&
        sigma / range < options.scaleHintMaxRelSigma) {
      tracker.setScaleHint(std::clamp(z0Sum / z0Weight / range, options.track.scale.minScale,
                                      options.track.scale.maxScale));
    } else {
      tracker.clearScaleHint();
    }
  }
};

VisualServo::VisualServo(const robot::Devices& devices, const StereoCalibration& calibration,
                         const ServoOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(devices, calibration, options);
}

VisualServo::~VisualServo() = default;

const ServoOptions& VisualServo::options() const {
  return impl_->options;
}
const robot::CameraModel& VisualServo::camera() const {
  return impl_->camera;
}
SupervisorState VisualServo::state() const {
  return impl_->supervisor.state();
}
bool VisualServo::finished() const {
  return impl_->supervisor.finished();
}
const std::vector<Transition>& VisualServo::transitions() const {
  return impl_->supervisor.transitions();
}
int VisualServo::losses() const {
  return impl_->supervisor.losses();
}
int VisualServo::reacquisitions() const {
  return impl_->supervisor.reacquisitions();
}
const CycleRecord& VisualServo::last() const {
  return impl_->record;
}
const robot::StereoFrame& VisualServo::frame() const {
  return impl_->frame;
}
Point2d VisualServo::desiredPixel() const {
  return impl_->gaze.desired();
}
double VisualServo::designationRange() const {
  return impl_->range0;
}
const DesignationReport& VisualServo::designationReport() const {
  return impl_->tracker.getDesignation();
}

bool VisualServo::designate(Point2d pixel) {
  Impl& m = *impl_;
  const double t = m.devices.clock->now();
  if (!m.haveFrame && !m.grab()) {
    m.supervisor.refuse(t, m.cycles, "no camera frame to designate in");
    return false;
  }
  // Range first: a depth given before designation is the tracker's scale reference.
  const Impl::Ranged r = m.rangeAt(pixel);
  const robot::HeadState h = m.devices.head->state();
  const std::optional<robot::Attitude> att = m.attitude();
  m.keeper = RangeKeeper(m.options.drive);
  m.range0 = r.valid ? r.estimate.range : kNaN;
  m.progress = 0.0;
  m.z0Sum = 0.0;
  m.z0Weight = 0.0;
  try {
    m.tracker.initTracking(view(m.frame.left), pixel);
  } catch (const InvalidArgument& e) {
    m.designated = false;
    m.supervisor.refuse(t, m.cycles, e.what());
    return false;
  }
  if (r.valid) {
    m.keeper.add(RangeSample{m.frame.time, r.estimate.range, r.estimate.sigma, 0.0,
                             m.elevationOf(pixel, h, att)});
    m.noteRange(r.estimate.range, r.estimate.sigma);
  } else {
    m.keeper.missed(m.frame.time);
  }
  m.roll0 = att ? imageRollDeg(m.options.head, att->roll, att->pitch, h.pan, h.tilt) : 0.0;
  m.designated = true;
  m.havePrev = false;
  m.supervisor.designate(
      t, m.cycles,
      "feature designated at (" + formatNumber(pixel.x) + ", " + formatNumber(pixel.y) +
          "), range " +
          (r.valid ? formatNumber(r.estimate.range) + " m" : "unknown (" + r.status + ")"));
  return true;
}

void VisualServo::approach() {
  impl_->supervisor.approach(impl_->devices.clock->now(), impl_->cycles);
}

void VisualServo::abort(const std::string& why) {
  Impl& m = *impl_;
  m.devices.base->stop();
  m.devices.head->commandRates(0.0, 0.0);
  m.limiter.baseStopped();
  m.supervisor.abort(m.devices.clock->now(), m.cycles, why);
}

const CycleRecord& VisualServo::cycle() {
  return impl_->runCycle();
}

const CycleRecord& VisualServo::Impl::runCycle() {
  using S = SupervisorState;
  record = CycleRecord{};
  record.cycle = cycles++;
  record.time = devices.clock->now();
  record.disparity = kNaN;
  record.rangeMeasuredM = kNaN;
  record.range = kNaN;
  record.rangeSigma = kNaN;
  record.tiltRange = kNaN;
  record.state = supervisor.state();

  if (!grab()) {
    record.frame = false;
    ++dropped;
    if (dropped >= options.maxDroppedFrames || supervisor.state() != S::kApproaching) {
      stopBase();
    } else {
      devices.base->command(limiter.last().v, limiter.last().w);  // keep the watchdog fed
    }
    return record;
  }
  dropped = 0;
  record.frame = true;
  record.frameTime = frame.time;
  const robot::HeadState head = devices.head->state();
  const robot::BaseState base = devices.base->state();
  const std::optional<robot::Attitude> att = attitude();
  record.head = head;
  record.base = base;
  record.attitude = att;

  const S before = supervisor.state();
  if (!designated || before == S::kIdle || before == S::kAborted) {
    if (before == S::kAborted) {
      stopBase();
      devices.head->commandRates(0.0, 0.0);
    }
    return record;
  }

  // Hints from the vehicle's own motion since the last frame.
  const double dt = havePrev ? std::max(0.0, frame.time - prevTime) : 0.0;
  const double yawRate = att ? att->yawRate : 0.5 * (base.w + prevBase.w);
  if (havePrev && options.motionHints) {
    BodyMotion b;
    b.forward = base.odometer - prevBase.odometer;
    b.yaw = yawRate * dt;
    if (att && prevAttitude) {
      b.roll = att->roll - prevAttitude->roll;
      b.pitch = att->pitch - prevAttitude->pitch;
    }
    const Point2d from = tracker.getResult().position;
    record.motionHint =
        predictImageMotion(options.head, camera, from, keeper.measured(), prevHead.pan,
                           prevHead.tilt, head.pan - prevHead.pan, head.tilt - prevHead.tilt, b);
    tracker.setMotionHint(record.motionHint.x, record.motionHint.y);
  }
  if (options.rollFromAttitude && att) {
    record.rollHintDeg =
        imageRollDeg(options.head, att->roll, att->pitch, head.pan, head.tilt) - roll0;
    tracker.setRollHint(record.rollHintDeg);
  }

  // Progress toward the feature since the last frame: the distance driven projected on the
  // line of sight (bearing and elevation of the last position).
  if (havePrev) {
    const Point2d last = tracker.getResult().position;
    progress += (base.odometer - prevBase.odometer) * std::cos(bearingOf(last, prevHead)) *
                std::cos(elevationOf(last, prevHead, prevAttitude));
  }
  scaleHint(keeper.current(progress), keeper.sigma());

  // Track.
  record.track = tracker.trackFrame(view(frame.left));
  const TrackResult& tr = record.track;
  const bool sighted = tr.level != TrackLevel::kNone && isTracked(tr.state);

  // Range, when due.
  if (sighted && keeper.due(frame.time)) {
    record.rangeMeasured = true;
    const Ranged r = rangeAt(tr.position);
    record.disparity = r.disparity;
    if (r.valid) {
      record.rangeValid = true;
      record.rangeMeasuredM = r.estimate.range;
      keeper.add(RangeSample{frame.time, r.estimate.range, r.estimate.sigma, progress,
                             elevationOf(tr.position, head, att)});
      noteRange(r.estimate.range, r.estimate.sigma);
    } else {
      record.rangeStatus = r.status;
      keeper.missed(frame.time);
    }
  }
  record.range = keeper.current(progress);
  record.bearing = bearingOf(tr.position, head);
  if (options.drive.bearingFromBodyCentre && std::isfinite(record.range)) {
    const double el = elevationOf(tr.position, head, att);
    record.bearing = bodyBearing(options.head, record.bearing, record.range * std::cos(el));
  }
  record.rangeSigma = keeper.sigma();
  record.tiltRange = keeper.tiltRange(elevationOf(tr.position, head, att));

  // Gaze servo and drive law.
  GazeInput gi;
  gi.feature = tr.position;
  gi.depth = std::isfinite(record.range) ? std::max(record.range, 0.3) : 0.0;
  gi.pan = head.pan;
  gi.tilt = head.tilt;
  {
    const double a = options.feedForwardLead;
    const Commands& last = limiter.last();
    gi.v = (1.0 - a) * base.v + a * last.v;
    gi.w = (1.0 - a) * yawRate + a * last.w;
  }
  gi.haveAttitudeRates = att.has_value();
  if (att) {
    gi.rollRate = att->rollRate;
    gi.pitchRate = att->pitchRate;
  }
  gi.feedback = sighted;
  record.gaze = gaze.compute(gi);

  DriveInput di;
  di.bearing = record.bearing;
  di.range = record.range;
  di.sigma = record.rangeSigma;
  di.rangeFresh = record.rangeValid;
  di.tiltRange = record.tiltRange;
  di.weak = tr.state == TrackState::kWeak;
  record.drive = law.decide(di);

  // Supervisor.
  SupervisorInput si;
  si.time = frame.time;
  si.cycle = record.cycle;
  si.tracking = isTracked(tr.state);
  si.lost = isLost(tr.state);
  si.gazeErrorPx = record.gaze.errorNorm;
  si.haveRange = keeper.have();
  si.stop = record.drive.stop;
  si.stopReason = record.drive.reason;
  const S now = supervisor.update(si);
  record.state = now;

  // Commands.
  Commands want;
  const bool driving = now == S::kApproaching;
  if (driving) {
    want.v = record.drive.v;
    want.w = record.drive.w;
  }
  const bool fixating = now == S::kDesignated || now == S::kFixating || now == S::kApproaching ||
                        now == S::kReacquired || now == S::kArrived;
  if (fixating) {
    want.panRate = record.gaze.panRate;
    want.tiltRate = record.gaze.tiltRate;
  }
  const Commands c = limiter.apply(want, frame.time, record.limited);
  if (driving) {
    devices.base->command(c.v, c.w);
    record.sent = c;
  } else {
    stopBase();
    record.sent.v = 0.0;
    record.sent.w = 0.0;
  }
  if (now == S::kSearching) {
    const vpImagePoint target = tracker.getSearchTarget();
    const Point2d want2 = gaze.desired();
    auto [pan, tilt] = anglesToBring(options.head, camera, target.get_j(), target.get_i(), want2.x,
                                     want2.y, head.pan, head.tilt);
    const robot::HeadLimits lim = devices.head->limits();
    pan = std::clamp(pan, lim.panMin, lim.panMax);
    tilt = std::clamp(tilt, lim.tiltMin, lim.tiltMax);
    devices.head->commandAngles(pan, tilt);
    record.headAngles = true;
    record.headPanTarget = pan;
    record.headTiltTarget = tilt;
  } else if (fixating) {
    devices.head->commandRates(c.panRate, c.tiltRate);
    record.sent.panRate = c.panRate;
    record.sent.tiltRate = c.tiltRate;
  } else {
    devices.head->commandRates(0.0, 0.0);
  }

  havePrev = true;
  prevTime = frame.time;
  prevHead = head;
  prevBase = base;
  prevAttitude = att;
  return record;
}

}  // namespace vsr::control
