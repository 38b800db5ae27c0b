// SPDX-License-Identifier: GPL-2.0-or-later
#include "image_header.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace vsr::imageio::detail {
namespace {

using Bytes = std::span<const std::uint8_t>;

constexpr std::array<std::uint8_t, 8> kPngSignature{0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
constexpr std::uint32_t kPngMaxLength = 0x7FFFFFFFU;  // chunk lengths and sides (PNG spec 5.3)

std::uint32_t be32(Bytes b, std::size_t at) {
  return (static_cast<std::uint32_t>(b[at]) << 24) | (static_cast<std::uint32_t>(b[at + 1]) << 16) |
         (static_cast<std::uint32_t>(b[at + 2]) << 8) | static_cast<std::uint32_t>(b[at + 3]);
}

std::uint32_t be16(Bytes b, std::size_t at) {
  return (static_cast<std::uint32_t>(b[at]) << 8) | static_cast<std::uint32_t>(b[at + 1]);
}

std::string at(std::size_t offset) {
  return "at byte " + std::to_string(offset);
}

// A chunk type as text when it is four letters (as every valid one is), else in hex.
std::string chunkName(Bytes b, std::size_t at) {
  std::string name;
  bool letters = true;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto c = static_cast<char>(b[at + i]);
    letters = letters && ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'));
    name += c;
  }
  if (letters) return "'" + name + "'";
  char hex[16];
  std::snprintf(hex, sizeof hex, "%02X%02X%02X%02X", b[at], b[at + 1], b[at + 2], b[at + 3]);
  return std::string("0x") + hex;
}

Inspection fail(Inspection r, const std::string& problem) {
  r.problem = problem;
  return r;
}

bool isSof(std::uint8_t m) {
  // SOF0-SOF15 except DHT (C4), JPG (C8) and DAC (CC), which share the range.
  return m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
}

bool isStandalone(std::uint8_t m) {
  return (m >= 0xD0 && m <= 0xD7) || m == 0x01;  // RSTn and TEM carry no length
}

// "SOS marker (FF DA)" and the like, for messages.
std::string markerName(std::uint8_t m) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "FF %02X", m);
  std::string name;
  if (isSof(m)) {
    name = "SOF" + std::to_string(m - 0xC0);
  } else if (m >= 0xE0 && m <= 0xEF) {
    name = "APP" + std::to_string(m - 0xE0);
  } else {
    switch (m) {
      case 0xC4: name = "DHT"; break;
      case 0xCC: name = "DAC"; break;
      case 0xD8: name = "SOI"; break;
      case 0xD9: name = "EOI"; break;
      case 0xDA: name = "SOS"; break;
      case 0xDB: name = "DQT"; break;
      case 0xDC: name = "DNL"; break;
      case 0xDD: name = "DRI"; break;
      case 0xFE: name = "COM"; break;
      default: name = "marker"; break;
    }
  }
  return name + " (" + hex + ")";
}

}  // namespace

Inspection inspect(Bytes bytes) {
  if (bytes.size() >= 4 &&
      std::equal(kPngSignature.begin(), kPngSignature.begin() + 4, bytes.begin()))
    return inspectPng(bytes);
  if (bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) return inspectJpeg(bytes);
  return {};
}

Inspection inspectPng(Bytes b) {
  Inspection r;
  r.format = Format::png;
  if (b.size() < kPngSignature.size()) {
    return fail(
        r, "truncated: the PNG ends inside its signature (" + std::to_string(b.size()) + " bytes)");
  }
  if (!std::equal(kPngSignature.begin(), kPngSignature.end(), b.begin()))
    return fail(r, "corrupt: the PNG signature is damaged");
  // The IHDR chunk comes first: length 13, type, width, height, five one-byte fields, CRC.
  constexpr std::size_t kIhdrEnd = 8 + 8 + 13 + 4;
  if (b.size() < kIhdrEnd) return fail(r, "truncated: the PNG ends inside its IHDR chunk");
  if (be32(b, 8) != 13 || chunkName(b, 12) != "'IHDR'") {
    return fail(r, "corrupt: the PNG's first chunk is " + chunkName(b, 12) + " of length " +
                       std::to_string(be32(b, 8)) + ", not IHDR of length 13");
  }
  const Dimensions d{be32(b, 16), be32(b, 20)};
  if (d.width == 0 || d.height == 0 || d.width > kPngMaxLength || d.height > kPngMaxLength) {
    return fail(r, "corrupt: the PNG's IHDR chunk gives the size " + std::to_string(d.width) + "x" +
                       std::to_string(d.height));
  }
  r.dimensions = d;
  // Chunk after chunk: length, type, data, CRC. Whatever follows IEND is ignored (as libpng
  // does), so only a missing IEND is an error.
  std::size_t pos = 8;
  while (true) {
    if (b.size() - pos < 8) {
      return fail(
          r, "truncated: the PNG ends " + at(b.size()) + " between chunks, with no IEND chunk");
    }
    const std::uint32_t length = be32(b, pos);
    const std::string type = chunkName(b, pos + 4);
    if (length > kPngMaxLength) {
      return fail(r, "corrupt: the PNG's " + type + " chunk " + at(pos) + " claims " +
                         std::to_string(length) + " bytes, over the PNG limit 2^31 - 1");
    }
    if (b.size() - pos < std::size_t{length} + 12) {
      return fail(r, "truncated: the PNG ends inside its " + type + " chunk " + at(pos) +
                         " (the chunk needs " + std::to_string(std::size_t{length} + 12) +
                         " bytes, " + std::to_string(b.size() - pos) +
                         " are left), with no IEND chunk");
    }
    if (type == "'IEND'") return r;
    pos += std::size_t{length} + 12;
  }
}

Inspection inspectJpeg(Bytes b) {
  Inspection r;
  r.format = Format::jpeg;
  std::optional<std::size_t> lastSos;  // offset of the last SOS marker seen
  const auto truncated = [&](const std::string& where) {
    std::string msg = "truncated: the JPEG ends " + where + ", with no EOI marker (FF D9)";
    if (lastSos) msg += " after its last scan (SOS marker (FF DA) " + at(*lastSos) + ")";
    return fail(r, msg);
  };
  std::size_t pos = 2;  // after SOI
  while (true) {
    // The next marker: FF, any number of FF fill bytes, the code. Stray bytes before it are
    // skipped, as libjpeg does (with a warning).
    const auto ff = std::find(b.begin() + static_cast<std::ptrdiff_t>(pos), b.end(), 0xFF);
    pos = static_cast<std::size_t>(ff - b.begin());
    while (pos < b.size() && b[pos] == 0xFF) ++pos;
    if (pos >= b.size()) return truncated(at(b.size()) + " looking for the next marker");
    const std::uint8_t m = b[pos];
    const std::size_t markerAt = pos - 1;
    ++pos;
    if (m == 0x00 || isStandalone(m)) continue;  // a stray stuffed byte or restart marker
    if (m == 0xD9) {
      if (!lastSos)
        return fail(r, "corrupt: the JPEG's EOI marker (FF D9) " + at(markerAt) +
                           " comes before any scan (SOS, FF DA)");
      return r;  // what follows the image's end is ignored
    }
    if (m == 0xD8)
      return fail(r, "corrupt: the JPEG has a second SOI marker (FF D8) " + at(markerAt));
    // A segment: two length bytes (counting themselves), then its data.
    if (b.size() - pos < 2) return truncated("inside its " + markerName(m) + " " + at(markerAt));
    const std::uint32_t length = be16(b, pos);
    if (length < 2) {
      return fail(r, "corrupt: the JPEG's " + markerName(m) + " " + at(markerAt) +
                         " has the length " + std::to_string(length));
    }
    if (b.size() - pos < length) {
      return truncated("inside its " + markerName(m) + " segment " + at(markerAt));
    }
    if (isSof(m) && !r.dimensions) {
      // Precision (1 byte), height (2), width (2), components.
      if (length < 8) {
        return fail(r, "corrupt: the JPEG's frame header " + markerName(m) + " " + at(markerAt) +
                           " is " + std::to_string(length) + " bytes long");
      }
      const Dimensions d{be16(b, pos + 5), be16(b, pos + 3)};
      if (d.width == 0 || d.height == 0) {
        return fail(r, "corrupt: the JPEG's frame header " + markerName(m) + " gives the size " +
                           std::to_string(d.width) + "x" + std::to_string(d.height));
      }
      r.dimensions = d;
    }
    pos += length;
    if (m != 0xDA) continue;
    if (!r.dimensions) {
      return fail(r, "corrupt: the JPEG's scan (SOS marker (FF DA) " + at(markerAt) +
                         ") comes before any frame header (SOF)");
    }
    lastSos = markerAt;
    // The entropy-coded data: an FF in it is followed by 00 (a stuffed byte) or a restart
    // marker; any other code after FF is the marker that ends the scan.
    while (true) {
      const auto next = std::find(b.begin() + static_cast<std::ptrdiff_t>(pos), b.end(), 0xFF);
      pos = static_cast<std::size_t>(next - b.begin());
      if (b.size() - pos < 2) return truncated("inside the scan data");
      const std::uint8_t code = b[pos + 1];
      if (code == 0x00 || (code >= 0xD0 && code <= 0xD7)) {
        pos += 2;
        continue;
      }
      break;  // the marker loop above reads it (fill bytes included)
    }
  }
}

}  // namespace vsr::imageio::detail
