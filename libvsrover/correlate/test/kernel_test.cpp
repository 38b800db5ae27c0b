// SPDX-License-Identifier: GPL-2.0-or-later
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "random_signs.h"

#include "vsrover/core/error.h"
#include "vsrover/correlate/surface_kernel.h"

namespace vsr {
namespace {

struct Case {
  Size image;
  Size templ;
};

class EveryKernel : public ::testing::TestWithParam<Case> {};

// The comparisons below cover only the kernels this CPU runs; say which, so a pass on a machine
// without AVX-512 is not read as a check of the AVX-512 kernel.
std::string logComparedKernels() {
  std::string compared;
  std::string missing;
  for (Kernel k : {Kernel::kScalar, Kernel::kPopcnt, Kernel::kAvx2, Kernel::kAvx512}) {
    std::string& list = kernelAvailable(k) ? compared : missing;
    list += (list.empty() ? "" : ",") + std::string(kernelName(k));
  }
  ::testing::Test::RecordProperty("kernels_compared", compared);
  ::testing::Test::RecordProperty("kernels_not_on_this_cpu", missing.empty() ? "none" : missing);
  std::printf("kernels compared: %s; not on this CPU: %s\n", compared.c_str(),
              missing.empty() ? "none" : missing.c_str());
  return compared;
}

// Every available kernel equals the per-bit definition, position by position, for template
// widths on both sides of the 32-bit pairing and the 64-bit chunk limits, and odd heights.
TEST_P(EveryKernel, BitIdenticalToPerBitReference) {
  const Case c = GetParam();
  const SignImage img = testing::randomSigns(c.image, 17);
  const SignImage src = testing::randomSigns(c.image, 18);
  const SignTemplate t = SignTemplate::cut(src, c.templ.width / 2, c.templ.height / 2, c.templ);
  const int nx = c.image.width - c.templ.width + 1;
  const int ny = c.image.height - c.templ.height + 1;
  std::vector<std::int32_t> expected(static_cast<std::size_t>(nx * ny));
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x)
      expected[static_cast<std::size_t>(y * nx + x)] = testing::naiveScore(t, img, x, y);
  }
  ASSERT_FALSE(availableKernels().empty());
  logComparedKernels();
  for (Kernel k : availableKernels()) {
    std::vector<std::int32_t> got(expected.size(), -1);
    SurfaceScratch scratch;
    SurfaceJob job;
    job.image = BitPlane{img.signRow(0), img.wordsPerRow(), img.width(), img.height()};
    job.templ = BitPlane{t.row(0), t.chunksPerRow(), t.width(), t.height()};
    job.nx = nx;
    job.ny = ny;
    job.scores = got.data();
    scoreSurface(job, scratch, k);
    ASSERT_EQ(got, expected) << "kernel " << kernelName(k) << ", template " << toString(c.templ);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, EveryKernel,
                         ::testing::Values(Case{{128, 120}, {32, 32}}, Case{{100, 70}, {16, 16}},
                                           Case{{150, 90}, {64, 64}}, Case{{90, 61}, {31, 33}},
                                           Case{{140, 80}, {33, 17}}, Case{{200, 75}, {65, 9}},
                                           Case{{260, 40}, {129, 5}}, Case{{70, 70}, {4, 4}},
                                           Case{{64, 64}, {64, 64}}, Case{{300, 20}, {48, 11}}));

TEST(Kernels, SubWindowEqualsFullSurfaceCrop) {
  const SignImage img = testing::randomSigns(Size{128, 120}, 3);
  const SignTemplate t = SignTemplate::cut(testing::randomSigns(Size{128, 120}, 4), 40, 40);
  logComparedKernels();
  for (Kernel k : availableKernels()) {
    SurfaceScratch scratch;
    std::vector<std::int32_t> got(11 * 13);
    SurfaceJob job;
    job.image = BitPlane{img.signRow(0), img.wordsPerRow(), img.width(), img.height()};
    job.templ = BitPlane{t.row(0), t.chunksPerRow(), t.width(), t.height()};
    job.x0 = 50;
    job.y0 = 20;
    job.nx = 11;
    job.ny = 13;
    job.scores = got.data();
    scoreSurface(job, scratch, k);
    for (int y = 0; y < 13; ++y) {
      for (int x = 0; x < 11; ++x) {
        ASSERT_EQ(got[static_cast<std::size_t>(y * 11 + x)],
                  testing::naiveScore(t, img, 50 + x, 20 + y))
            << kernelName(k);
      }
    }
  }
}

TEST(Kernels, NamesParseAndUnknownIsRefused) {
  for (Kernel k :
       {Kernel::kAuto, Kernel::kScalar, Kernel::kPopcnt, Kernel::kAvx2, Kernel::kAvx512}) {
    EXPECT_EQ(parseKernel(kernelName(k)), k);
  }
  EXPECT_THROW((void)parseKernel("neon"), InvalidArgument);
  EXPECT_TRUE(kernelAvailable(Kernel::kScalar));
  EXPECT_TRUE(kernelAvailable(bestKernel()));
  EXPECT_NE(bestKernel(), Kernel::kAuto);
}

}  // namespace
}  // namespace vsr
