// SPDX-License-Identifier: GPL-2.0-or-later
// Private: the portable inner loop, included by lanes_scalar.cpp (default flags) and
// lanes_popcnt.cpp (-mpopcnt) before surface_driver.inl.
#include <bit>
#include <cstddef>
#include <cstdint>

namespace {  // NOLINT(cert-dcl59-cpp, google-build-namespaces): one copy per including file

// Four positions at a time with the sums in registers; template words stay in L1.
inline void accumulateLanes(const std::uint64_t* lanes, int n, std::ptrdiff_t stride,
                            const std::uint64_t* templ, int count, std::int32_t* acc) {
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    int s0 = 0;
    int s1 = 0;
    int s2 = 0;
    int s3 = 0;
    const std::uint64_t* l = lanes + i;
    for (int k = 0; k < count; ++k, l += stride) {
      const std::uint64_t t = templ[k];
      s0 += std::popcount(l[0] ^ t);
      s1 += std::popcount(l[1] ^ t);
      s2 += std::popcount(l[2] ^ t);
      s3 += std::popcount(l[3] ^ t);
    }
    acc[i] += s0;
    acc[i + 1] += s1;
    acc[i + 2] += s2;
    acc[i + 3] += s3;
  }
  for (; i < n; ++i) {
    int s = 0;
    const std::uint64_t* l = lanes + i;
    for (int k = 0; k < count; ++k, l += stride) s += std::popcount(*l ^ templ[k]);
    acc[i] += s;
  }
}

}  // namespace
