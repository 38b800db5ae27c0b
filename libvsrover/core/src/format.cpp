// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace vsr {
namespace {

// std::to_chars writes "inf" and "nan" for non-finite values itself. A general form takes at
// most 24 characters, a fixed form of up to 17 decimals at most 309 + 1 + 17 + 1.
constexpr std::size_t kBuffer = 340;

}  // namespace

std::string formatNumber(double v, int significant) {
  std::array<char, kBuffer> buf{};
  const std::to_chars_result r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general,
                    std::clamp(significant, 1, 17));
  return std::string(buf.data(), r.ptr);
}

std::string formatFixed(double v, int decimals) {
  if (!std::isfinite(v)) return formatNumber(v);
  std::array<char, kBuffer> buf{};
  const std::to_chars_result r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed,
                    std::clamp(decimals, 0, 17));
  if (r.ec != std::errc()) return formatNumber(v, 17);  // cannot happen with kBuffer
  return std::string(buf.data(), r.ptr);
}

std::string formatFixedOr(double v, int decimals, std::string_view notFinite) {
  return std::isfinite(v) ? formatFixed(v, decimals) : std::string(notFinite);
}

}  // namespace vsr
