// SPDX-License-Identifier: GPL-2.0-or-later
// Kernel table of non-x86 builds (ARM, ...): the portable scalar kernel only. std::popcount
// compiles to the target's own population-count instruction where it has one (AArch64: CNT).
#include "lane_kernels.h"

namespace vsr::detail {

SurfaceFn surfaceFunction(Kernel kernel) {
  return kernel == Kernel::kScalar ? &scoreSurfaceScalar : nullptr;
}

bool cpuSupports(Kernel kernel) {
  return kernel == Kernel::kScalar;
}

}  // namespace vsr::detail
