// SPDX-License-Identifier: GPL-2.0-or-later
// The popcount-throughput bound of vsr-bench correlator: XOR + population count + add over
// words, built for the machine's scalar popcount instruction (x86 POPCNT, ARM CNT).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vsr::bench {

/// Sum over i of popcount(words[i] ^ t).
std::int64_t xorPopcountSum(const std::uint64_t* words, std::size_t n, std::uint64_t t);

}  // namespace vsr::bench
