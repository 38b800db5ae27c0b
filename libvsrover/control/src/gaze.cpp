// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/gaze.h"

#include <algorithm>
#include <cmath>

#include <visp3/core/vpColVector.h>
#include <visp3/robot/vpRobot.h>
#include <visp3/vs/vpAdaptiveGain.h>

#include "option_checks.h"

#include "vsrover/core/format.h"

namespace vsr::control {

GazeOptions GazeOptions::paper() {
  GazeOptions o;
  o.lambdaNear = 1.2;
  o.lambdaFar = 1.2;
  o.deadbandPx = 2.5;
  o.feedForward = false;
  o.feedForwardAttitude = false;
  return o;
}

void GazeOptions::validate() const {
  const std::string c = "gaze";
  detail::inRange(c, "lambda_near", lambdaNear, 1e-3, 100.0);
  detail::inRange(c, "lambda_far", lambdaFar, 1e-3, lambdaNear);
  detail::inRange(c, "lambda_slope", lambdaSlope, 1e-3, 1e4);
  detail::inRange(c, "deadband_px", deadbandPx, 0.0, 50.0);
  detail::inRange(c, "max_rate", maxRate, 1e-3, 10.0);
  detail::inRange(c, "offset.x", offset.x, -1e4, 1e4);
  detail::inRange(c, "offset.y", offset.y, -1e4, 1e4);
  detail::inRange(c, "default_depth", defaultDepth, 0.1, 1e4);
}

GazeController::GazeController(const GazeOptions& options, const HeadGeometry& geometry,
                               const robot::CameraModel& camera)
    : options_(options), geometry_(geometry), camera_(camera) {
  options_.validate();
  geometry_.validate();
  if (!(camera.px > 0.0) || !(camera.py > 0.0)) {
    throw InvalidArgument("gaze: camera focal lengths px = " + formatNumber(camera.px) +
                          ", py = " + formatNumber(camera.py) + " must be > 0");
  }
  task_.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task_.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task_.set_cVe(geometry_.cVe());
  task_.set_eJe(HeadGeometry::eJe(0.0));
  if (options_.lambdaFar < options_.lambdaNear) {
    task_.setLambda(vpAdaptiveGain(options_.lambdaNear, options_.lambdaFar, options_.lambdaSlope));
  } else {
    task_.setLambda(options_.lambdaNear);
  }
  s_.buildFrom(0.0, 0.0, options_.defaultDepth);
  sd_.buildFrom(0.0, 0.0, options_.defaultDepth);
  task_.addFeature(s_, sd_);
}

GazeController::~GazeController() {
  task_.kill();
}

Point2d GazeController::desired() const {
  return Point2d{camera_.u0 + options_.offset.x, camera_.v0 + options_.offset.y};
}

GazeCommand GazeController::compute(const GazeInput& in) {
  GazeCommand out;
  const Point2d d = desired();
  out.errorPx = Point2d{in.feature.x - d.x, in.feature.y - d.y};
  out.errorNorm = std::hypot(out.errorPx.x, out.errorPx.y);
  const double Z = in.depth > 0.0 ? in.depth : options_.defaultDepth;
  const double x = (in.feature.x - camera_.u0) / camera_.px;
  const double y = (in.feature.y - camera_.v0) / camera_.py;
  s_.buildFrom(x, y, Z);
  sd_.buildFrom((d.x - camera_.u0) / camera_.px, (d.y - camera_.v0) / camera_.py, Z);
  const vpMatrix eJe = HeadGeometry::eJe(in.tilt);
  task_.set_eJe(eJe);

  vpColVector qdot(2, 0.0);
  out.inDeadband = out.errorNorm <= options_.deadbandPx;
  if (in.feedback && !out.inDeadband) {
    qdot = task_.computeControlLaw();
    const double einf = std::max(std::abs(x - sd_.get_x()), std::abs(y - sd_.get_y()));
    out.lambda = options_.lambdaFar < options_.lambdaNear
                     ? vpAdaptiveGain(options_.lambdaNear, options_.lambdaFar, options_.lambdaSlope)
                           .value(einf)
                     : options_.lambdaNear;
  }

  if (options_.feedForward) {
    // Camera twist caused by the base: cVb * (v, 0, 0, wx, wy, wz) in the body frame, then the
    // joint rates that cancel its image motion.
    vpColVector bV(6, 0.0);
    bV[0] = in.v;
    bV[5] = in.w;
    if (options_.feedForwardAttitude && in.haveAttitudeRates) {
      bV[3] = in.rollRate;    // roll: about +x (left side up)
      bV[4] = -in.pitchRate;  // pitch nose up: about -y
    }
    const vpHomogeneousMatrix cMb = geometry_.bMc(in.pan, in.tilt).inverse();
    const vpMatrix L = s_.interaction();
    const vpColVector sdot = L * (vpVelocityTwistMatrix(cMb) * bV);
    const vpMatrix J = L * vpMatrix(geometry_.cVe()) * eJe;
    const vpColVector ff = -(J.pseudoInverse() * sdot);
    out.feedForwardPan = ff[0];
    out.feedForwardTilt = ff[1];
    qdot += ff;
  }

  vpColVector qmax(2, options_.maxRate);
  const vpColVector sat = vpRobot::saturateVelocities(qdot, qmax);
  out.saturated = std::abs(sat[0] - qdot[0]) > 1e-12 || std::abs(sat[1] - qdot[1]) > 1e-12;
  out.panRate = sat[0];
  out.tiltRate = sat[1];
  return out;
}

Point2d predictImageMotion(const HeadGeometry& geometry, const robot::CameraModel& camera,
                           Point2d pixel, double depth, double pan, double tilt, double dpan,
                           double dtilt, const BodyMotion& body) {
  vpFeaturePoint s;
  s.buildFrom((pixel.x - camera.u0) / camera.px, (pixel.y - camera.v0) / camera.py,
              depth > 0.0 ? depth : 10.0);
  const vpMatrix L = s.interaction();
  vpColVector dq(2);
  dq[0] = dpan;
  dq[1] = dtilt;
  vpColVector db(6, 0.0);
  db[0] = body.forward;
  db[3] = body.roll;
  db[4] = -body.pitch;
  db[5] = body.yaw;
  const vpHomogeneousMatrix cMb = geometry.bMc(pan, tilt).inverse();
  const vpColVector dc =
      vpMatrix(geometry.cVe()) * (HeadGeometry::eJe(tilt) * dq) + vpVelocityTwistMatrix(cMb) * db;
  const vpColVector ds = L * dc;
  return Point2d{camera.px * ds[0], camera.py * ds[1]};
}

}  // namespace vsr::control
