// SPDX-License-Identifier: GPL-2.0-or-later
// The byte-level look at an image before any decoder sees it (private to the layer): which
// format the bytes claim, the dimensions their header gives, and whether a PNG reaches its IEND
// chunk and a JPEG its EOI marker. Walking the chunk and segment structure (rather than looking
// for the end marker's bytes anywhere) is what tells a JPEG's own EOI from the one closing an
// EXIF thumbnail inside an APP1 segment, and tolerates whatever follows the end.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace vsr::imageio::detail {

/// The formats whose headers are read here; every other format is left to the decoder.
enum class Format { png, jpeg, other };

/// Width and height as the header states them (not yet checked against any budget).
struct Dimensions {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

/// What the bytes say about themselves.
struct Inspection {
  Format format = Format::other;
  /// From the PNG IHDR chunk or the JPEG frame header (SOF); none for other formats or when
  /// the header is not there.
  std::optional<Dimensions> dimensions;
  /// Empty when the structure is whole; otherwise the rest of a sentence "<source> is ...",
  /// starting with "truncated: " or "corrupt: " and naming the marker or chunk concerned.
  std::string problem;
};

/// Looks at \p bytes: PNG (signature 89 'P' 'N' 'G'), JPEG (SOI, FF D8) or other.
[[nodiscard]] Inspection inspect(std::span<const std::uint8_t> bytes);

/// The PNG walk: signature, IHDR first, then chunk after chunk up to IEND.
[[nodiscard]] Inspection inspectPng(std::span<const std::uint8_t> bytes);

/// The JPEG walk: segment after segment from SOI, across each scan's entropy-coded data, up to
/// the EOI marker after the last scan.
[[nodiscard]] Inspection inspectJpeg(std::span<const std::uint8_t> bytes);

}  // namespace vsr::imageio::detail
