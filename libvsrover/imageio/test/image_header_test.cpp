// SPDX-License-Identifier: GPL-2.0-or-later
// The byte-level walks on hand-made PNG and JPEG structures: each case differs from a whole
// image by one thing, so each refusal is the walk's own (no decoder runs here).
#include "image_header.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vsr::imageio::detail {
namespace {

using Bytes = std::vector<std::uint8_t>;

void append(Bytes& b, const Bytes& more) {
  b.insert(b.end(), more.begin(), more.end());
}

void be32(Bytes& b, std::uint32_t v) {
  append(b, {static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
             static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)});
}

// A PNG chunk with a dummy CRC (the walk does not check CRCs; the decoder does).
void chunk(Bytes& b, const std::string& type, const Bytes& data) {
  be32(b, static_cast<std::uint32_t>(data.size()));
  append(b, Bytes(type.begin(), type.end()));
  append(b, data);
  be32(b, 0);
}

Bytes ihdr(std::uint32_t w, std::uint32_t h) {
  Bytes d;
  be32(d, w);
  be32(d, h);
  append(d, {8, 0, 0, 0, 0});
  return d;
}

Bytes png(std::uint32_t w, std::uint32_t h, bool withEnd = true) {
  Bytes b{0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  chunk(b, "IHDR", ihdr(w, h));
  chunk(b, "IDAT", Bytes(40, 0x55));
  chunk(b, "IDAT", Bytes(40, 0xAA));
  if (withEnd) chunk(b, "IEND", {});
  return b;
}

// A JPEG segment: marker, length (counting itself), data.
void segment(Bytes& b, std::uint8_t marker, const Bytes& data) {
  const auto n = static_cast<std::uint32_t>(data.size() + 2);
  append(b, {0xFF, marker, static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n)});
  append(b, data);
}

Bytes sof(std::uint32_t w, std::uint32_t h) {
  return {8,
          static_cast<std::uint8_t>(h >> 8),
          static_cast<std::uint8_t>(h),
          static_cast<std::uint8_t>(w >> 8),
          static_cast<std::uint8_t>(w),
          1,
          1,
          0x11,
          0};
}

const Bytes kSos{1, 1, 0, 0, 63, 0};  // one component, full spectral range
// Entropy-coded data with a stuffed FF 00 and a restart marker in it, as real scans have.
const Bytes kScan{0x12, 0x34, 0xFF, 0x00, 0x56, 0xFF, 0xD0, 0x78, 0x9A};

// A 16x8 baseline image, its own structure preceded by an APP1 segment that holds a 4x2
// thumbnail with its own SOI, SOF, SOS and EOI (as an EXIF thumbnail does).
Bytes jpegWithThumbnail(bool withEnd = true) {
  Bytes thumb{0xFF, 0xD8};
  segment(thumb, 0xC0, sof(4, 2));
  segment(thumb, 0xDA, kSos);
  append(thumb, kScan);
  append(thumb, {0xFF, 0xD9});
  Bytes app1{'E', 'x', 'i', 'f', 0, 0};
  append(app1, thumb);
  Bytes b{0xFF, 0xD8};
  segment(b, 0xE1, app1);
  segment(b, 0xDB, Bytes(65, 1));
  segment(b, 0xC0, sof(16, 8));
  segment(b, 0xC4, Bytes(20, 2));
  segment(b, 0xDA, kSos);
  append(b, kScan);
  if (withEnd) append(b, {0xFF, 0xD9});
  return b;
}

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PngWalk, AWholePngGivesItsIhdrSize) {
  const Inspection r = inspect(png(640, 480));
  EXPECT_EQ(r.format, Format::png);
  ASSERT_TRUE(r.dimensions);
  EXPECT_EQ(r.dimensions->width, 640U);
  EXPECT_EQ(r.dimensions->height, 480U);
  EXPECT_TRUE(r.problem.empty()) << r.problem;
}

TEST(PngWalk, BytesAfterIendAreIgnored) {
  Bytes b = png(3, 2);
  append(b, Bytes(100, 0xFF));
  EXPECT_TRUE(inspect(b).problem.empty()) << inspect(b).problem;
}

TEST(PngWalk, NoIendIsTruncated) {
  const Inspection r = inspect(png(3, 2, false));
  EXPECT_TRUE(mentions(r.problem, "truncated")) << r.problem;
  EXPECT_TRUE(mentions(r.problem, "no IEND chunk")) << r.problem;
}

TEST(PngWalk, EndingInsideAChunkNamesIt) {
  Bytes b = png(3, 2);
  b.resize(8 + 25 + 52 + 20);  // inside the second IDAT (at byte 85)
  const Inspection r = inspect(b);
  EXPECT_TRUE(mentions(r.problem, "truncated: the PNG ends inside its 'IDAT' chunk at byte 85"))
      << r.problem;
  ASSERT_TRUE(r.dimensions);  // the header was there: its size is still known
  EXPECT_EQ(r.dimensions->width, 3U);
}

TEST(PngWalk, EndingInsideTheSignatureOrIhdrIsTruncated) {
  const Bytes whole = png(3, 2);
  for (const std::size_t n : {std::size_t{5}, std::size_t{20}}) {
    const Inspection r = inspect(Bytes(whole.begin(), whole.begin() + static_cast<long>(n)));
    EXPECT_EQ(r.format, Format::png);
    EXPECT_TRUE(mentions(r.problem, "truncated")) << n << ": " << r.problem;
    EXPECT_FALSE(r.dimensions);
  }
}

TEST(PngWalk, AFirstChunkOtherThanIhdrOrAZeroSideIsCorrupt) {
  Bytes b{0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  chunk(b, "IDAT", Bytes(13, 0));
  chunk(b, "IEND", {});
  EXPECT_TRUE(mentions(inspect(b).problem, "corrupt: the PNG's first chunk is 'IDAT'"))
      << inspect(b).problem;
  EXPECT_TRUE(mentions(inspect(png(0, 5)).problem, "corrupt")) << inspect(png(0, 5)).problem;
  Bytes badSignature = png(3, 2);
  badSignature[5] = 0x00;
  EXPECT_TRUE(mentions(inspect(badSignature).problem, "signature"))
      << inspect(badSignature).problem;
}

TEST(PngWalk, AChunkLengthOverTheLimitIsCorrupt) {
  Bytes b = png(3, 2, false);
  be32(b, 0x80000000U);
  append(b, {'I', 'D', 'A', 'T'});
  EXPECT_TRUE(mentions(inspect(b).problem, "over the PNG limit")) << inspect(b).problem;
}

TEST(PngWalk, AHugeClaimedSizeIsReportedNotRefused) {
  // The walk reports what the header says; the budget is the reader's business.
  const Inspection r = inspect(png(60000, 60000));
  EXPECT_TRUE(r.problem.empty()) << r.problem;
  ASSERT_TRUE(r.dimensions);
  EXPECT_EQ(r.dimensions->width, 60000U);
}

TEST(JpegWalk, TheMainFrameHeaderGivesTheSizeNotTheThumbnails) {
  const Inspection r = inspect(jpegWithThumbnail());
  EXPECT_EQ(r.format, Format::jpeg);
  EXPECT_TRUE(r.problem.empty()) << r.problem;
  ASSERT_TRUE(r.dimensions);
  EXPECT_EQ(r.dimensions->width, 16U);
  EXPECT_EQ(r.dimensions->height, 8U);
}

TEST(JpegWalk, TheThumbnailsEoiDoesNotEndTheImage) {
  // The bytes hold FF D9 (the thumbnail's) but none after the main scan.
  const Bytes b = jpegWithThumbnail(false);
  const Inspection r = inspect(b);
  EXPECT_TRUE(mentions(r.problem, "truncated")) << r.problem;
  EXPECT_TRUE(mentions(r.problem, "no EOI marker (FF D9) after its last scan (SOS marker (FF DA)"))
      << r.problem;
}

TEST(JpegWalk, EveryCutBeforeTheEndIsTruncated) {
  const Bytes whole = jpegWithThumbnail();
  for (std::size_t n = 2; n < whole.size(); ++n) {
    const Inspection r = inspect(Bytes(whole.begin(), whole.begin() + static_cast<long>(n)));
    EXPECT_TRUE(mentions(r.problem, "truncated")) << "cut at " << n << ": " << r.problem;
  }
}

TEST(JpegWalk, BytesAfterEoiAreIgnoredEvenMarkerLikeOnes) {
  Bytes b = jpegWithThumbnail();
  append(b, {0xFF, 0xDA, 0x00, 0x10, 0xFF, 0xD8, 0x13, 0x37});
  EXPECT_TRUE(inspect(b).problem.empty()) << inspect(b).problem;
}

TEST(JpegWalk, AProgressiveImageEndsAfterItsLastScan) {
  Bytes b{0xFF, 0xD8};
  segment(b, 0xC2, sof(32, 16));  // SOF2: progressive
  for (int scan = 0; scan < 3; ++scan) {
    segment(b, 0xC4, Bytes(20, 2));
    segment(b, 0xDA, kSos);
    append(b, kScan);
  }
  Bytes whole = b;
  append(whole, {0xFF, 0xFF, 0xD9});  // fill byte before EOI
  EXPECT_TRUE(inspect(whole).problem.empty()) << inspect(whole).problem;
  ASSERT_TRUE(inspect(whole).dimensions);
  EXPECT_EQ(inspect(whole).dimensions->width, 32U);
  // Cut inside the third scan: the first two scans' ends are no image end.
  const Inspection cut = inspect(Bytes(b.begin(), b.end() - 3));
  EXPECT_TRUE(mentions(cut.problem, "truncated: the JPEG ends inside the scan data"))
      << cut.problem;
}

TEST(JpegWalk, EndingInsideASegmentNamesIt) {
  const Bytes whole = jpegWithThumbnail();
  // The DQT segment starts after SOI (2) and APP1 (4 + 6 + thumbnail).
  const Inspection r = inspect(Bytes(whole.begin(), whole.begin() + 10));
  EXPECT_TRUE(mentions(r.problem,
                       "truncated: the JPEG ends inside its APP1 (FF E1) segment at "
                       "byte 2"))
      << r.problem;
}

TEST(JpegWalk, AScanBeforeAFrameHeaderOrAnEarlyEoiIsCorrupt) {
  Bytes noSof{0xFF, 0xD8};
  segment(noSof, 0xDA, kSos);
  append(noSof, kScan);
  append(noSof, {0xFF, 0xD9});
  EXPECT_TRUE(mentions(inspect(noSof).problem, "before any frame header (SOF)"))
      << inspect(noSof).problem;
  Bytes noScan{0xFF, 0xD8};
  segment(noScan, 0xC0, sof(4, 4));
  append(noScan, {0xFF, 0xD9});
  EXPECT_TRUE(mentions(inspect(noScan).problem, "corrupt: the JPEG's EOI marker (FF D9) at byte"))
      << inspect(noScan).problem;
  Bytes zeroHeight{0xFF, 0xD8};
  segment(zeroHeight, 0xC0, sof(4, 0));
  EXPECT_TRUE(mentions(inspect(zeroHeight).problem, "gives the size 4x0"))
      << inspect(zeroHeight).problem;
}

TEST(OtherFormats, AreLeftToTheDecoder) {
  const std::string pgm = "P5\n4 2\n255\n01234567";
  const Inspection r = inspect(Bytes(pgm.begin(), pgm.end()));
  EXPECT_EQ(r.format, Format::other);
  EXPECT_FALSE(r.dimensions);
  EXPECT_TRUE(r.problem.empty());
  EXPECT_EQ(inspect(Bytes{0xFF}).format, Format::other);
  EXPECT_EQ(inspect(Bytes{}).format, Format::other);
}

}  // namespace
}  // namespace vsr::imageio::detail
