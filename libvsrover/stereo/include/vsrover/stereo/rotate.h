// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Rotating an image about its centre: how the relative roll of the two cameras is taken out of
/// the right image before it is correlated.
#pragma once

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"

namespace vsr {

/// Centre of rotation used for roll: the middle of the image, ((width - 1) / 2, (height - 1) / 2).
[[nodiscard]] Point2d imageCentre(Size size);

/// Rotates the content of \p src by \p degrees **counter-clockwise on screen** about
/// imageCentre() (the convention of vsr::test::Motion::rollDeg), bilinear interpolation, border
/// pixels replicated; \p dst gets the size of \p src. A point p of \p src lands at
/// rotatePoint(p, degrees, centre) in \p dst.
/// \throws vsr::InvalidArgument for an empty source or a non-finite angle.
void rotateImage(const GrayView& src, double degrees, GrayImage& dst);

/// Where point \p p goes under a counter-clockwise-on-screen rotation by \p degrees about
/// \p centre (image coordinates, y down).
[[nodiscard]] Point2d rotatePoint(Point2d p, double degrees, Point2d centre);

}  // namespace vsr
