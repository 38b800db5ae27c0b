// SPDX-License-Identifier: GPL-2.0-or-later
// Kernel table of x86-64 builds: scalar, popcnt and AVX2, chosen by what the CPU reports.
#include "lane_kernels.h"
#include "lane_kernels_x86.h"

namespace vsr::detail {

LaneKernel laneKernel(Kernel kernel) {
  switch (kernel) {
    case Kernel::kScalar: return &accumulateScalar;
    case Kernel::kPopcnt: return &accumulatePopcnt;
    case Kernel::kAvx2: return &accumulateAvx2;
    case Kernel::kAuto: break;
  }
  return nullptr;
}

bool cpuSupports(Kernel kernel) {
  switch (kernel) {
    case Kernel::kScalar: return true;
    case Kernel::kPopcnt: return __builtin_cpu_supports("popcnt") != 0;
    case Kernel::kAvx2:
      return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("popcnt") != 0;
    case Kernel::kAuto: break;
  }
  return false;
}

}  // namespace vsr::detail
