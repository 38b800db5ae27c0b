// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The correlation kernel on plain pointers, for callers that manage their own memory (an
/// embedded target) and for the Correlator.
///
/// Score at a position = number of template bits equal to the image bits under them
/// (width * height - popcount(template XOR image)). The portable scalar kernel builds on any
/// C++20 compiler (std::popcount); on x86-64 a hardware-popcnt build of the same code, an AVX2
/// kernel and an AVX-512 (VPOPCNTDQ) kernel are selected at run time. Every kernel gives
/// bit-identical scores.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace vsr {

/// Implementations of the kernel.
enum class Kernel {
  kAuto,    ///< The fastest one this CPU supports.
  kScalar,  ///< Portable C++ (std::popcount); the only one on non-x86 targets.
  kPopcnt,  ///< Same code compiled for the x86 POPCNT instruction.
  kAvx2,    ///< AVX2 byte-table popcount, four positions per vector.
  kAvx512,  ///< AVX-512 VPOPCNTDQ, eight positions per vector.
};

/// "auto", "scalar", "popcnt", "avx2" or "avx512".
std::string_view kernelName(Kernel kernel);
/// Parses a kernelName(); throws vsr::InvalidArgument naming the text otherwise.
Kernel parseKernel(std::string_view name);
/// True when \p kernel was built and this CPU can run it (kAuto is always available).
bool kernelAvailable(Kernel kernel);
/// Concrete kernels available here, slowest first.
std::vector<Kernel> availableKernels();
/// What kAuto resolves to. The environment variable VSR_KERNEL (a kernelName()) overrides it,
/// e.g. VSR_KERNEL=scalar to compare paths on the same machine.
Kernel bestKernel();

/// A packed bit plane: row r starts at words + r * wordsPerRow; pixel x is bit x % 64 of word
/// x / 64, least significant bit first.
struct BitPlane {
  const std::uint64_t* words = nullptr;
  std::ptrdiff_t wordsPerRow = 0;
  int width = 0;   ///< Pixels per row.
  int height = 0;  ///< Rows.
};

/// One surface computation. Positions are template top-left corners: scores[i * nx + j] is the
/// score with the template's top-left pixel on image pixel (x0 + j, y0 + i).
///
/// Requirements (checked by the Correlator, not here): the template fits at every position
/// (x0 + nx - 1 + templ.width <= image.width, likewise in y); image rows have at least one
/// readable word past the last pixel's word (SignImage guarantees it); bits past the template
/// width are zero.
struct SurfaceJob {
  BitPlane image;
  BitPlane templ;
  int x0 = 0;
  int y0 = 0;
  int nx = 0;
  int ny = 0;
  std::int32_t* scores = nullptr;  ///< nx * ny results, row-major.
};

/// Scratch memory for scoreSurface(), reused between calls so the hot path does not allocate
/// once it has grown to the largest job.
class SurfaceScratch {
 public:
  /// Buffers for jobs of \p ny position rows and templates of \p templateHeight rows.
  void reserve(int ny, int templateHeight);

 private:
  friend void scoreSurface(const SurfaceJob& job, SurfaceScratch& scratch, Kernel kernel);
  std::vector<std::uint64_t> lanes_;   // image windows of one strip of positions
  std::vector<std::uint64_t> paired_;  // the same, two 32-bit windows per word
  std::vector<std::uint64_t> templ_;   // template lanes of one chunk
};

/// Computes the score surface of \p job with \p kernel (kAuto: bestKernel()).
/// \throws vsr::InvalidArgument when \p kernel is not available on this machine.
void scoreSurface(const SurfaceJob& job, SurfaceScratch& scratch, Kernel kernel = Kernel::kAuto);

}  // namespace vsr
