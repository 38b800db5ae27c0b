// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/surface_kernel.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "lane_kernels.h"
#include "vsrover/core/error.h"

namespace vsr {
namespace {

constexpr Kernel kConcrete[] = {Kernel::kScalar, Kernel::kPopcnt, Kernel::kAvx2};

// The `bits` (<= 64) image bits of a row starting at bit `offset`. Reads word k + 1 even when
// the window fits in word k: the row padding makes that word readable (and zero past the end).
inline std::uint64_t window(const std::uint64_t* row, int offset, std::uint64_t mask) {
  const int k = offset >> 6;
  const int s = offset & 63;
  // (w1 << 1) << (63 - s) is w1 << (64 - s) without the undefined shift by 64 when s == 0.
  return ((row[k] >> s) | ((row[k + 1] << 1) << (63 - s))) & mask;
}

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
  }
  return "unknown";
}

Kernel parseKernel(std::string_view name) {
  for (Kernel k : {Kernel::kAuto, Kernel::kScalar, Kernel::kPopcnt, Kernel::kAvx2}) {
    if (name == kernelName(k)) return k;
  }
  throw InvalidArgument("unknown correlator kernel '" + std::string(name) +
                        "' (expected auto, scalar, popcnt or avx2)");
}

bool kernelAvailable(Kernel kernel) {
  if (kernel == Kernel::kAuto) return true;
  return detail::laneKernel(kernel) != nullptr && detail::cpuSupports(kernel);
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
  const auto rows = static_cast<std::size_t>(ny + templateHeight + 8);
  if (lanes_.size() < rows) lanes_.resize(rows);
  if (paired_.size() < rows) paired_.resize(rows);
  if (templ_.size() < static_cast<std::size_t>(templateHeight)) {
    templ_.resize(static_cast<std::size_t>(templateHeight));
  }
  if (mismatches_.size() < static_cast<std::size_t>(ny)) {
    mismatches_.resize(static_cast<std::size_t>(ny));
  }
}

void scoreSurface(const SurfaceJob& job, SurfaceScratch& scratch, Kernel kernel) {
  const detail::LaneKernel accumulate = detail::laneKernel(resolve(kernel));
  const int tw = job.templ.width;
  const int th = job.templ.height;
  const int rows = job.ny + th - 1;  // image rows touched by one column of positions
  // 8 spare lanes: the vector kernels may load past the last position of a block.
  scratch.reserve(job.ny, th);
  std::uint64_t* lanes = scratch.lanes_.data();
  std::uint64_t* paired = scratch.paired_.data();
  std::uint64_t* tl = scratch.templ_.data();
  std::int32_t* mism = scratch.mismatches_.data();
  const int chunks = (tw + 63) / 64;
  const std::int32_t total = tw * th;

  for (int j = 0; j < job.nx; ++j) {
    std::fill(mism, mism + job.ny, 0);
    for (int c = 0; c < chunks; ++c) {
      const int bits = std::min(64, tw - 64 * c);
      const std::uint64_t mask = bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
      const int offset = job.x0 + j + 64 * c;
      for (int r = 0; r < rows; ++r) {
        lanes[r] = window(job.image.words + (job.y0 + r) * job.image.wordsPerRow, offset, mask);
      }
      const std::uint64_t* trow = job.templ.words + c;
      if (bits <= 32) {
        // Two rows per word: lane i holds image rows i and i + 1 under template rows 2k, 2k + 1.
        for (int r = 0; r + 1 < rows; ++r) paired[r] = lanes[r] | (lanes[r + 1] << 32);
        const int pairs = th / 2;
        for (int k = 0; k < pairs; ++k) {
          tl[k] = trow[2 * k * job.templ.wordsPerRow] |
                  (trow[(2 * k + 1) * job.templ.wordsPerRow] << 32);
        }
        accumulate(paired, job.ny, 2, tl, pairs, mism);
        if (th % 2 != 0) {  // the last row on its own
          tl[0] = trow[(th - 1) * job.templ.wordsPerRow];
          accumulate(lanes + th - 1, job.ny, 1, tl, 1, mism);
        }
      } else {
        for (int k = 0; k < th; ++k) tl[k] = trow[k * job.templ.wordsPerRow];
        accumulate(lanes, job.ny, 1, tl, th, mism);
      }
    }
    std::int32_t* out = job.scores + j;
    for (int i = 0; i < job.ny; ++i) out[static_cast<std::ptrdiff_t>(i) * job.nx] = total - mism[i];
  }
}

}  // namespace vsr
