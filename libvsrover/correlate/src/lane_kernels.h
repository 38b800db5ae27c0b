// SPDX-License-Identifier: GPL-2.0-or-later
// Private: the inner loop of the correlator and the table of its builds.
#pragma once

#include <cstdint>

#include "vsrover/correlate/surface_kernel.h"

namespace vsr::detail {

/// acc[y] += sum_{k < count} popcount(lanes[y + stride * k] ^ templ[k]) for y in [0, ny).
///
/// A "lane" is one 64-bit word of image bits under the template: a whole template row chunk
/// (widths 33..64), or two 32-bit rows packed together (widths <= 32, stride 2), so that one
/// popcount scores two template rows.
using LaneKernel = void (*)(const std::uint64_t* lanes, int ny, int stride,
                            const std::uint64_t* templ, int count, std::int32_t* acc);

/// Portable build (std::popcount with the target's default instruction set).
void accumulateScalar(const std::uint64_t* lanes, int ny, int stride, const std::uint64_t* templ,
                      int count, std::int32_t* acc);

/// The build of \p kernel (a concrete kernel), or nullptr when it was not compiled in.
LaneKernel laneKernel(Kernel kernel);
/// True when the CPU can execute \p kernel's build.
bool cpuSupports(Kernel kernel);

}  // namespace vsr::detail
