// SPDX-License-Identifier: GPL-2.0-or-later
// Span kernels of non-x86 builds: the scalar kernel only.
#include "raster.h"

namespace vsr::sim::detail {

RasterFn rasterFunction(int kernel) {
  return kernel == 1 ? &rasterScalar : nullptr;
}

ExposeFn exposeFunction(int kernel) {
  return kernel == 1 ? &exposeRowScalar : nullptr;
}

SkyRowFn skyRowFunction(int kernel) {
  return kernel == 1 ? &skyRowScalar : nullptr;
}

bool rasterCpuSupports(int kernel) {
  return kernel == 1;
}

}  // namespace vsr::sim::detail
