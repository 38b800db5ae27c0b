// SPDX-License-Identifier: GPL-2.0-or-later
// The portable build: the target's default instruction set.
#include "lane_kernels.h"
#include "lanes_portable.inl"
#include "surface_driver.inl"

namespace vsr::detail {

void scoreSurfaceScalar(const SurfaceJob& job, const SurfaceBuffers& buffers) {
  scoreSurfaceWith(job, buffers);
}

}  // namespace vsr::detail
