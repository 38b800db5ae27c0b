// SPDX-License-Identifier: GPL-2.0-or-later
// Kernel table of x86-64 builds, chosen by what the CPU reports.
#include "lane_kernels.h"
#include "lane_kernels_x86.h"

namespace vsr::detail {

SurfaceFn surfaceFunction(Kernel kernel) {
  switch (kernel) {
    case Kernel::kScalar: return &scoreSurfaceScalar;
    case Kernel::kPopcnt: return &scoreSurfacePopcnt;
    case Kernel::kAvx2: return &scoreSurfaceAvx2;
    case Kernel::kAvx512: return &scoreSurfaceAvx512;
    case Kernel::kAuto: break;
  }
  return nullptr;
}

bool cpuSupports(Kernel kernel) {
  __builtin_cpu_init();
  switch (kernel) {
    case Kernel::kScalar: return true;
    case Kernel::kPopcnt: return __builtin_cpu_supports("popcnt") != 0;
    case Kernel::kAvx2:
      return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("popcnt") != 0;
    case Kernel::kAvx512:
      return __builtin_cpu_supports("avx512f") != 0 &&
             __builtin_cpu_supports("avx512vpopcntdq") != 0;
    case Kernel::kAuto: break;
  }
  return false;
}

}  // namespace vsr::detail
