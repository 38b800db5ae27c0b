// SPDX-License-Identifier: GPL-2.0-or-later
// Compiled with -mpopcnt on x86-64 (CMake), so std::popcount is the hardware instruction.
#include "popcount_bound.h"

#include <bit>

namespace vsr::bench {

std::int64_t xorPopcountSum(const std::uint64_t* words, std::size_t n, std::uint64_t t) {
  // Four independent sums, so the bound is throughput, not the latency of one add chain.
  std::int64_t s0 = 0;
  std::int64_t s1 = 0;
  std::int64_t s2 = 0;
  std::int64_t s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += std::popcount(words[i] ^ t);
    s1 += std::popcount(words[i + 1] ^ t);
    s2 += std::popcount(words[i + 2] ^ t);
    s3 += std::popcount(words[i + 3] ^ t);
  }
  for (; i < n; ++i) s0 += std::popcount(words[i] ^ t);
  return s0 + s1 + s2 + s3;
}

}  // namespace vsr::bench
