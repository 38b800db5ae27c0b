// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The one reader of image files in vsrover: 8-bit grey images from PNG, JPEG, PGM and whatever
/// else OpenCV decodes, refusing what OpenCV alone would let through.
///
/// OpenCV decodes the first half of a JPEG file with a warning on stderr and grey fill where the
/// data stops; a tracker then matches on an image that never existed. So every read here checks
/// the bytes before a decoder sees them:
/// - a PNG must reach its IEND chunk, a JPEG its EOI marker (FF D9) after its last scan (SOS,
///   FF DA); an EXIF thumbnail's own EOI inside an APP1 segment does not count, and bytes after
///   the end are ignored. Otherwise the image is refused as truncated, naming what is missing.
/// - the image's width and height, read from the PNG IHDR chunk or the JPEG frame header (SOF),
///   must fit ImageReadOptions::maxPixels before anything is decoded: a 100-byte header that
///   claims 60000x60000 allocates nothing. Other formats are checked after decoding.
/// - the file itself must fit ImageReadOptions::maxFileBytes before it is read (it is read whole
///   into memory and decoded from there).
/// A decoder failure is an error too (corrupt data, or no format OpenCV reads).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include <opencv2/core/mat.hpp>

#include "vsrover/core/image.h"

namespace vsr::imageio {

/// What one read may cost: the bounds are checked before the expensive step they bound.
struct ImageReadOptions {
  /// Largest image accepted, width x height in pixels. Default 100'000'000 (100 megapixels):
  /// twice the largest stills of today's consumer cameras (about 50 MP) and over 300 times a
  /// rover frame (640x480), so no real input meets it, while a decode at the limit holds at
  /// most a few hundred MB (the grey result, plus OpenCV's colour rows for formats it converts
  /// after decoding). Range [1, 2^30] (2^30 is OpenCV's own decoder limit).
  std::int64_t maxPixels = 100'000'000;
  /// Largest file accepted, in bytes. Default 512 MiB: an uncompressed 24-bit image at the
  /// default pixel budget (BMP, PPM) is 300 MB, and compressed formats are far smaller; the
  /// whole file is held in memory while it decodes. Range [1, 2^31 - 1] (the largest buffer
  /// cv::imdecode takes).
  std::uintmax_t maxFileBytes = std::uintmax_t{512} * 1024 * 1024;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// Reads \p path as 8-bit grey (colour images are converted).
/// \throws vsr::IoError naming the file when it does not exist, is not a regular file, is empty,
///   cannot be read, is truncated (saying which marker or chunk is missing), is corrupt, or is
///   not an image format OpenCV reads.
/// \throws vsr::SizeError naming the file and the bound when the file is larger than
///   \p options.maxFileBytes or the image larger than \p options.maxPixels.
/// \throws vsr::InvalidArgument when \p options is out of range.
[[nodiscard]] GrayImage readGrayImage(const std::filesystem::path& path,
                                      const ImageReadOptions& options = {});

/// readGrayImage() as a continuous CV_8UC1 matrix, for code that works on cv::Mat.
[[nodiscard]] cv::Mat readGrayMat(const std::filesystem::path& path,
                                  const ImageReadOptions& options = {});

/// Decodes an image held in memory (a JPEG that came down a link, say) as 8-bit grey, with the
/// checks of readGrayImage(); \p bytes stand for the file, so maxFileBytes bounds their size.
/// \p what names the source in error messages ("the template window's JPEG"): a message reads
/// "<what> is truncated: ...".
/// \throws vsr::IoError, vsr::SizeError, vsr::InvalidArgument as readGrayImage() does.
[[nodiscard]] GrayImage decodeGrayImage(std::span<const std::uint8_t> bytes, std::string_view what,
                                        const ImageReadOptions& options = {});

/// Writes \p image to \p path (format from the extension; PNG at the highest compression).
/// \throws vsr::InvalidArgument for an empty image; vsr::IoError naming the file when it cannot
///   be written.
void writeGrayImage(const std::filesystem::path& path, const GrayView& image);

}  // namespace vsr::imageio
