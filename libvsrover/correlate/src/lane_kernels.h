// SPDX-License-Identifier: GPL-2.0-or-later
// Private: the builds of the correlation kernel and how they are selected.
#pragma once

#include <cstdint>

#include "vsrover/correlate/surface_kernel.h"

namespace vsr::detail {

/// Scratch buffers of one surface computation, sized by scoreSurface().
struct SurfaceBuffers {
  std::uint64_t* lanes;   // (rows x strip) image windows, row-major
  std::uint64_t* paired;  // (rows x strip) two vertically adjacent 32-bit windows per word
  std::uint64_t* templ;   // template lanes of one chunk (>= template height words)
};

/// Width of the column strips the driver processes at once (keeps the lane buffers in L1/L2).
inline constexpr int kStripWidth = 64;

/// A full build of the kernel: fills job.scores. Each build is the same driver
/// (surface_driver.inl) compiled for one instruction set around its own inner loop.
using SurfaceFn = void (*)(const SurfaceJob& job, const SurfaceBuffers& buffers);

/// Portable build (std::popcount with the target's default instruction set).
void scoreSurfaceScalar(const SurfaceJob& job, const SurfaceBuffers& buffers);

/// The build of \p kernel (a concrete kernel), or nullptr when it was not compiled in.
SurfaceFn surfaceFunction(Kernel kernel);
/// True when the CPU can execute \p kernel's build.
bool cpuSupports(Kernel kernel);

}  // namespace vsr::detail
