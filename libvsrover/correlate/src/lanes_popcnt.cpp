// SPDX-License-Identifier: GPL-2.0-or-later
// Compiled with -mpopcnt (x86-64 only): the portable code with the hardware instruction.
#include "lane_kernels_x86.h"
#include "lanes_portable.inl"

namespace vsr::detail {

void accumulatePopcnt(const std::uint64_t* lanes, int ny, int stride, const std::uint64_t* templ,
                      int count, std::int32_t* acc) {
  accumulateLanes(lanes, ny, stride, templ, count, acc);
}

}  // namespace vsr::detail
