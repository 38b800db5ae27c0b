// SPDX-License-Identifier: GPL-2.0-or-later
// Private: body of the portable lane kernel, included by lanes_scalar.cpp (default flags) and
// lanes_popcnt.cpp (-mpopcnt). Internal linkage keeps the two compiled copies apart: an inline
// function with external linkage would let the linker keep just one of them.
#include <bit>
#include <cstdint>

namespace {  // NOLINT(cert-dcl59-cpp, google-build-namespaces): one copy per including file

// Four positions at a time, accumulators in registers; the template words stay in L1.
inline void accumulateLanes(const std::uint64_t* lanes, int ny, int stride,
                            const std::uint64_t* templ, int count, std::int32_t* acc) {
  int y = 0;
  for (; y + 4 <= ny; y += 4) {
    int s0 = 0;
    int s1 = 0;
    int s2 = 0;
    int s3 = 0;
    const std::uint64_t* l = lanes + y;
    for (int k = 0; k < count; ++k, l += stride) {
      const std::uint64_t t = templ[k];
      s0 += std::popcount(l[0] ^ t);
      s1 += std::popcount(l[1] ^ t);
      s2 += std::popcount(l[2] ^ t);
      s3 += std::popcount(l[3] ^ t);
    }
    acc[y] += s0;
    acc[y + 1] += s1;
    acc[y + 2] += s2;
    acc[y + 3] += s3;
  }
  for (; y < ny; ++y) {
    int s = 0;
    const std::uint64_t* l = lanes + y;
    for (int k = 0; k < count; ++k, l += stride) s += std::popcount(*l ^ templ[k]);
    acc[y] += s;
  }
}

}  // namespace
