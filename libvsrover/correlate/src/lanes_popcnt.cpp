// SPDX-License-Identifier: GPL-2.0-or-later
// Compiled with -mpopcnt (x86-64 only): the portable code with the hardware instruction.
#include "lane_kernels_x86.h"
#include "lanes_portable.inl"
#include "surface_driver.inl"

namespace vsr::detail {

void scoreSurfacePopcnt(const SurfaceJob& job, const SurfaceBuffers& buffers) {
  scoreSurfaceWith(job, buffers);
}

}  // namespace vsr::detail
