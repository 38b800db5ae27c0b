// SPDX-License-Identifier: GPL-2.0-or-later
// Private: kernel builds that exist only on x86-64 (see lane_kernels.h for the contract).
#pragma once

#include "lane_kernels.h"

namespace vsr::detail {

void scoreSurfacePopcnt(const SurfaceJob& job, const SurfaceBuffers& buffers);
void scoreSurfaceAvx2(const SurfaceJob& job, const SurfaceBuffers& buffers);
void scoreSurfaceAvx512(const SurfaceJob& job, const SurfaceBuffers& buffers);

}  // namespace vsr::detail
