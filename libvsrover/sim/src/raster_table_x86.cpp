// SPDX-License-Identifier: GPL-2.0-or-later
// Span kernels of x86-64 builds, chosen by what the CPU reports.
#include "raster.h"

namespace vsr::sim::detail {

RasterFn rasterFunction(int kernel) {
  switch (kernel) {
    case 1: return &rasterScalar;
    case 2: return &rasterAvx2;
    case 3: return &rasterAvx512;
    default: return nullptr;
  }
}

ExposeFn exposeFunction(int kernel) {
  switch (kernel) {
    case 1: return &exposeRowScalar;
    case 2: return &exposeRowAvx2;
    default: return nullptr;
  }
}

SkyRowFn skyRowFunction(int kernel) {
  switch (kernel) {
    case 1: return &skyRowScalar;
    case 2: return &skyRowAvx2;
    default: return nullptr;
  }
}

bool rasterCpuSupports(int kernel) {
  __builtin_cpu_init();
  if (kernel == 1) return true;
  if (kernel == 2) return __builtin_cpu_supports("avx2") != 0;
  if (kernel == 3) {
    return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512bw") != 0 &&
           __builtin_cpu_supports("avx512vl") != 0;
  }
  return false;
}

}  // namespace vsr::sim::detail
