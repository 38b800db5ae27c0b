// SPDX-License-Identifier: GPL-2.0-or-later
#include "lane_kernels.h"
#include "lanes_portable.inl"

namespace vsr::detail {

void accumulateScalar(const std::uint64_t* lanes, int ny, int stride, const std::uint64_t* templ,
                      int count, std::int32_t* acc) {
  accumulateLanes(lanes, ny, stride, templ, count, acc);
}

}  // namespace vsr::detail
