// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace vsr {
namespace {

// Length of the UTF-8 character starting at text[i] (1 .. 4), or 0 when the bytes there are not
// one (a stray continuation byte, a truncated sequence, an over-long or surrogate form).
std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80;
  unsigned char hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const unsigned char d = b(i + k);
    if (d < (k == 1 ? lo : 0x80) || d > (k == 1 ? hi : 0xBF)) return 0;
  }
  return n;
}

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

std::string formatExcerpt(std::string_view text, std::size_t maxBytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t n = utf8Length(text, i);
    if (i + std::max<std::size_t>(n, 1) > maxBytes) break;
    const auto c = static_cast<unsigned char>(text[i]);
    if (n == 0 || c < 0x20 || c == 0x7F) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::optional<double> parseFiniteNumber(std::string_view text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace vsr
