// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/surface_kernel.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "lane_kernels.h"

#include "vsrover/core/error.h"

namespace vsr {
namespace {

constexpr Kernel kConcrete[] = {Kernel::kScalar, Kernel::kPopcnt, Kernel::kAvx2, Kernel::kAvx512};

Kernel resolve(Kernel kernel) {
  if (kernel == Kernel::kAuto) return bestKernel();
  if (!kernelAvailable(kernel)) {
    throw InvalidArgument("correlator kernel '" + std::string(kernelName(kernel)) +
                          "' is not available on this machine");
  }
  return kernel;
}

Kernel detectBest() {
  if (const char* env = std::getenv("VSR_KERNEL"); env != nullptr && *env != '\0') {
    const Kernel forced = parseKernel(env);
    if (forced != Kernel::kAuto) {
      if (!kernelAvailable(forced)) {
        throw InvalidArgument("VSR_KERNEL=" + std::string(env) +
                              " names a kernel this machine cannot run");
      }
      return forced;
    }
  }
  Kernel best = Kernel::kScalar;
  for (Kernel k : kConcrete) {
    if (kernelAvailable(k)) best = k;
  }
  return best;
}

}  // namespace

std::string_view kernelName(Kernel kernel) {
  switch (kernel) {
    case Kernel::kAuto: return "auto";
    case Kernel::kScalar: return "scalar";
    case Kernel::kPopcnt: return "popcnt";
    case Kernel::kAvx2: return "avx2";
    case Kernel::kAvx512: return "avx512";
  }
  return "unknown";
}

Kernel parseKernel(std::string_view name) {
  for (Kernel k :
       {Kernel::kAuto, Kernel::kScalar, Kernel::kPopcnt, Kernel::kAvx2, Kernel::kAvx512}) {
    if (name == kernelName(k)) return k;
  }
  throw InvalidArgument("unknown correlator kernel '" + std::string(name) +
                        "' (expected auto, scalar, popcnt, avx2 or avx512)");
}

bool kernelAvailable(Kernel kernel) {
  if (kernel == Kernel::kAuto) return true;
  return detail::surfaceFunction(kernel) != nullptr && detail::cpuSupports(kernel);
}

std::vector<Kernel> availableKernels() {
  std::vector<Kernel> out;
  for (Kernel k : kConcrete) {
    if (kernelAvailable(k)) out.push_back(k);
  }
  return out;
}

Kernel bestKernel() {
  static const Kernel best = detectBest();
  return best;
}

void SurfaceScratch::reserve(int ny, int templateHeight) {
  const auto lanes = static_cast<std::size_t>(ny + templateHeight) * detail::kStripWidth;
  if (lanes_.size() < lanes) lanes_.resize(lanes);
  if (paired_.size() < lanes) paired_.resize(lanes);
  if (templ_.size() < static_cast<std::size_t>(templateHeight)) {
    templ_.resize(static_cast<std::size_t>(templateHeight));
  }
}

void scoreSurface(const SurfaceJob& job, SurfaceScratch& scratch, Kernel kernel) {
  const detail::SurfaceFn fn = detail::surfaceFunction(resolve(kernel));
  scratch.reserve(job.ny, job.templ.height);
  fn(job,
     detail::SurfaceBuffers{scratch.lanes_.data(), scratch.paired_.data(), scratch.templ_.data()});
}

}  // namespace vsr
