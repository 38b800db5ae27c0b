// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Kinematics of the mast head the controller needs: where the (left) camera sits relative to
/// the pan and tilt axes, the pan-tilt Jacobian for ViSP's eye-in-hand servo
/// (vpServo::EYEINHAND_L_cVe_eJe), the camera's pose on the body, and the roll of the image
/// content caused by the chassis attitude.
///
/// Frames (the same as the simulator's, docs/simulator.md):
/// - body b: origin at the centre of the middle axle, x forward, y left, z up; attitude
///   roll (positive left side up, i.e. right side down) and pitch (positive nose up).
/// - head h: bMh = T(mast) Rz(pan) Ry(-tilt): pan counter-clockwise seen from above (0 looks
///   along the body's x), tilt positive looking up; both axes pass through the mast point.
/// - end effector e = h (the servo's "e" frame moves with both joints).
/// - camera c (ViSP): x right in the image, y down, z along the optical axis, at
///   (forward, left, up) from the head origin: hMc = [x_c = -y_h, y_c = -z_h, z_c = x_h | t].
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>

#include "vsrover/robot/state.h"

namespace vsr::control {

/// Where the left camera is on the mast. Defaults: the paper's Marsokhod (mast 1.3 m above the
/// centre axle, 0.3 m left of centre) with the simulator's stereo head (optical centres 5 cm
/// ahead of the tilt axis, left camera half the 25 cm baseline to the left).
struct HeadGeometry {
  double mastX = 0.0;           ///< Pan axis in the body frame (m). Default 0.
  double mastY = 0.3;           ///< Default 0.3 (left of centre).
  double mastZ = 1.3;           ///< Default 1.3 (above the centre axle).
  double cameraForward = 0.05;  ///< Left optical centre ahead of the tilt axis (m). Default 0.05.
  double cameraLeft = 0.125;    ///< Left optical centre left of the pan axis (m). Default 0.125.
  double cameraUp = 0.0;        ///< Left optical centre above the tilt axis (m). Default 0.

  /// \throws vsr::InvalidArgument naming the field (each within +-5 m, finite).
  void validate() const;

  /// Camera pose in the head frame (head <- camera), constant.
  [[nodiscard]] vpHomogeneousMatrix hMc() const;
  /// Head pose in the body frame for the joint angles (rad).
  [[nodiscard]] vpHomogeneousMatrix bMh(double pan, double tilt) const;
  /// Camera pose in the body frame.
  [[nodiscard]] vpHomogeneousMatrix bMc(double pan, double tilt) const;
  /// The servo's constant cVe (e = head frame).
  [[nodiscard]] vpVelocityTwistMatrix cVe() const;
  /// The servo's eJe (6x2, columns pan rate and tilt rate), head-frame twist per joint rate.
  [[nodiscard]] static vpMatrix eJe(double tilt);
};

/// Rotation of the image content (degrees, counter-clockwise on screen positive, the tracker's
/// convention) caused by the chassis attitude for head angles (\p pan, \p tilt): the angle by
/// which the world's vertical leans in the image. 0 on level ground. The angle is that of an
/// image with square pixels (normalised coordinates); the paper's 128x120 sign image of a
/// 28 x 26 degree camera has square pixels to 1 %.
double imageRollDeg(const HeadGeometry& g, double roll, double pitch, double pan, double tilt);

/// Elevation (rad, positive up) of the line of sight through pixel (\p u, \p v) of the left
/// camera, for head angles and chassis attitude (roll, pitch; 0 when unknown).
double lineOfSightElevation(const HeadGeometry& g, const robot::CameraModel& cam, double u,
                            double v, double pan, double tilt, double roll, double pitch);

/// Bearing (rad, from the body's heading, positive left) of a point seen from the mast at
/// bearing \p mastBearing and horizontal distance \p horizontalRange (m) from the pan axis, as
/// seen from the body origin (the centre of the middle axle): the mast sits mastY to the side.
/// \p horizontalRange <= 0 or NaN: \p mastBearing.
double bodyBearing(const HeadGeometry& g, double mastBearing, double horizontalRange);

/// Head angles (pan, tilt) that bring pixel (\p u, \p v) of the left camera to the pixel
/// (\p uc, \p vc), from the current angles, by the direction of the pixel's ray: exact for
/// (uc, vc) at the principal point and a camera on both axes; the centimetre offsets of the
/// camera from the axes (parallax) and off-centre (uc, vc) are taken to first order. Used to
/// point the head at search-pattern points, where a few pixels do not matter.
std::pair<double, double> anglesToBring(const HeadGeometry& g, const robot::CameraModel& cam,
                                        double u, double v, double uc, double vc, double pan,
                                        double tilt);

}  // namespace vsr::control
