// SPDX-License-Identifier: GPL-2.0-or-later
// Private: lane kernels that exist only in x86-64 builds (see lane_kernels.h for the contract).
#pragma once

#include <cstdint>

namespace vsr::detail {

void accumulatePopcnt(const std::uint64_t* lanes, int ny, int stride, const std::uint64_t* templ,
                      int count, std::int32_t* acc);
void accumulateAvx2(const std::uint64_t* lanes, int ny, int stride, const std::uint64_t* templ,
                    int count, std::int32_t* acc);

}  // namespace vsr::detail
