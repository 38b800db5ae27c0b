// SPDX-License-Identifier: GPL-2.0-or-later
// The image reader on real images from the Debian packages (aloeL.jpg: a 1282x1110 JPEG with an
// EXIF thumbnail; gravel.png: a 512x512 grey PNG; Klimt.pgm) and on damaged copies of them made
// here: cut in half, junk appended, a header claiming a huge size, a flipped byte.
#include "vsrover/imageio/image_file.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/data.h"

namespace vsr::imageio {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

Bytes bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Bytes firstHalf(const Bytes& b) {
  return Bytes(b.begin(), b.begin() + static_cast<long>(b.size() / 2));
}

// The exception's message when \p f throws an E, else a failure.
template <class E, class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no exception";
  return {};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool sameImage(const GrayImage& a, const GrayImage& b) {
  if (a.size() != b.size()) return false;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (a(x, y) != b(x, y)) return false;
    }
  }
  return true;
}

GrayImage fromMat(const cv::Mat& m) {
  EXPECT_EQ(m.type(), CV_8UC1);
  return test::toGrayImage(m);
}

class ImageFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vsr_imageio_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const Bytes& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),  // NOLINT
               static_cast<std::streamsize>(bytes.size()));
    return p;
  }

  fs::path dir_;
  const fs::path aloe_ = test::dataFile("aloeL.jpg");
  const fs::path gravel_ = test::dataFile("gravel.png");
};

TEST_F(ImageFile, AWholeJpegAndPngReadAsOpenCvReadsThem) {
  const GrayImage aloe = readGrayImage(aloe_);
  EXPECT_EQ(aloe.width(), 1282);
  EXPECT_EQ(aloe.height(), 1110);
  EXPECT_TRUE(sameImage(aloe, fromMat(cv::imread(aloe_.string(), cv::IMREAD_GRAYSCALE))));
  const GrayImage gravel = readGrayImage(gravel_);
  EXPECT_EQ(gravel.width(), 512);
  EXPECT_TRUE(sameImage(gravel, fromMat(cv::imread(gravel_.string(), cv::IMREAD_GRAYSCALE))));
  const cv::Mat m = readGrayMat(gravel_);
  EXPECT_EQ(m.type(), CV_8UC1);
  EXPECT_TRUE(m.isContinuous());
  EXPECT_TRUE(sameImage(gravel, fromMat(m)));
  // A format whose header is not read here (PGM) goes through the decoder alone.
  const fs::path klimt = test::dataFile("Klimt/Klimt.pgm");
  EXPECT_TRUE(
      sameImage(readGrayImage(klimt), fromMat(cv::imread(klimt.string(), cv::IMREAD_GRAYSCALE))));
}

TEST_F(ImageFile, TheFirstHalfOfAJpegIsTruncatedThoughItHoldsTheThumbnailsEoi) {
  // OpenCV alone decodes these bytes (grey below the cut) with a warning on stderr.
  const Bytes half = firstHalf(bytesOf(aloe_));
  const fs::path p = write("aloe_half.jpg", half);
  const std::string e = messageOf<IoError>([&] { (void)readGrayImage(p); });
  EXPECT_TRUE(has(e, "image '" + p.string() + "' is truncated")) << e;
  EXPECT_TRUE(has(e, "no EOI marker (FF D9) after its last scan")) << e;
  const std::string d =
      messageOf<IoError>([&] { (void)decodeGrayImage(half, "the downlinked JPEG"); });
  EXPECT_TRUE(has(d, "the downlinked JPEG is truncated")) << d;
}

TEST_F(ImageFile, TheFirstHalfOfAPngIsTruncated) {
  const fs::path p = write("gravel_half.png", firstHalf(bytesOf(gravel_)));
  const std::string e = messageOf<IoError>([&] { (void)readGrayMat(p); });
  EXPECT_TRUE(has(e, "image '" + p.string() + "' is truncated")) << e;
  EXPECT_TRUE(has(e, "no IEND chunk")) << e;
}

TEST_F(ImageFile, JunkAfterTheJpegsEoiIsIgnored) {
  Bytes b = bytesOf(aloe_);
  // 100 bytes of junk, marker-like ones among them.
  for (int i = 0; i < 100; ++i) b.push_back(static_cast<std::uint8_t>(i % 3 == 0 ? 0xFF : 0xDA));
  EXPECT_TRUE(sameImage(readGrayImage(write("aloe_junk.jpg", b)), readGrayImage(aloe_)));
}

TEST_F(ImageFile, APngHeaderClaiming60000x60000IsRefusedBeforeDecoding) {
  Bytes b = bytesOf(gravel_);
  for (const std::size_t at : {std::size_t{16}, std::size_t{20}}) {  // IHDR width, height
    b[at] = 0;
    b[at + 1] = 0;
    b[at + 2] = 0xEA;  // 60000 = 0xEA60
    b[at + 3] = 0x60;
  }
  // The IHDR's CRC no longer matches: had the decoder run, libpng would have refused the chunk
  // (an IoError). A SizeError shows the budget refused it first.
  const fs::path p = write("huge.png", b);
  const std::string e = messageOf<SizeError>([&] { (void)readGrayImage(p); });
  EXPECT_TRUE(has(e, "image '" + p.string() + "' is 60000x60000 (3600000000 pixels)")) << e;
  EXPECT_TRUE(has(e, "over the budget of 100000000 pixels (ImageReadOptions::maxPixels")) << e;
  EXPECT_TRUE(has(e, "refused before decoding")) << e;
}

TEST_F(ImageFile, AJpegFrameHeaderClaiming60000x60000IsRefusedBeforeDecoding) {
  Bytes b = bytesOf(aloe_);
  // The main frame header (SOF0) of aloeL.jpg; the thumbnail's is inside APP1, before it.
  const Bytes sof0{0xFF, 0xC0, 0x00, 0x11, 0x08, 0x04, 0x56, 0x05, 0x02};  // 1110 x 1282
  const auto it = std::search(b.begin() + 5000, b.end(), sof0.begin(), sof0.end());
  ASSERT_NE(it, b.end());
  const auto at = static_cast<std::size_t>(it - b.begin());
  b[at + 5] = 0xEA;
  b[at + 6] = 0x60;
  b[at + 7] = 0xEA;
  b[at + 8] = 0x60;
  const std::string e = messageOf<SizeError>([&] { (void)decodeGrayImage(b, "the big JPEG"); });
  EXPECT_TRUE(has(e, "the big JPEG is 60000x60000")) << e;
  EXPECT_TRUE(has(e, "refused before decoding")) << e;
}

TEST_F(ImageFile, APixelBudgetBelowTheImageRefusesIt) {
  ImageReadOptions o;
  o.maxPixels = 1282 * 1110;
  EXPECT_EQ(readGrayImage(aloe_, o).width(), 1282);  // exactly at the budget: accepted
  o.maxPixels -= 1;
  const std::string e = messageOf<SizeError>([&] { (void)readGrayImage(aloe_, o); });
  EXPECT_TRUE(has(e, "is 1282x1110 (1423020 pixels), over the budget of 1423019 pixels")) << e;
  EXPECT_TRUE(has(e, "refused before decoding")) << e;  // from the JPEG frame header
  // A PGM is measured after decoding.
  const fs::path klimt = test::dataFile("Klimt/Klimt.pgm");
  const cv::Mat k = cv::imread(klimt.string(), cv::IMREAD_GRAYSCALE);
  o.maxPixels = static_cast<std::int64_t>(k.total()) - 1;
  const std::string ke = messageOf<SizeError>([&] { (void)readGrayImage(klimt, o); });
  EXPECT_TRUE(has(ke, "checked after decoding")) << ke;
}

TEST_F(ImageFile, AFileOverTheByteLimitIsRefusedBeforeItIsRead) {
  ImageReadOptions o;
  o.maxFileBytes = 1000;
  const std::string e = messageOf<SizeError>([&] { (void)readGrayImage(gravel_, o); });
  EXPECT_TRUE(
      has(e, "is " + std::to_string(fs::file_size(gravel_)) +
                      " bytes, over the limit of 1000 bytes (ImageReadOptions::maxFileBytes)"))
      << e;
  EXPECT_THROW((void)decodeGrayImage(bytesOf(gravel_), "bytes", o), SizeError);
}

TEST_F(ImageFile, CorruptDataInAWholePngIsRefused) {
  Bytes b = bytesOf(gravel_);
  b[b.size() / 2] ^= 0x5A;  // inside the image data: the chunk's CRC no longer matches
  const std::string e = messageOf<IoError>([&] { (void)readGrayImage(write("flipped.png", b)); });
  EXPECT_TRUE(has(e, "is corrupt")) << e;
}

TEST_F(ImageFile, MissingDirectoryTextAndEmptyFilesAreNamed) {
  const std::string missing =
      messageOf<IoError>([&] { (void)readGrayImage(dir_ / "no_such.png"); });
  EXPECT_TRUE(has(missing, "image '" + (dir_ / "no_such.png").string() + "' does not exist"))
      << missing;
  const std::string folder = messageOf<IoError>([&] { (void)readGrayImage(dir_); });
  EXPECT_TRUE(has(folder, "is not a regular file")) << folder;
  const std::string text = "not an image\n";
  const fs::path t = write("text.png", Bytes(text.begin(), text.end()));
  const std::string notImage = messageOf<IoError>([&] { (void)readGrayImage(t); });
  EXPECT_TRUE(has(notImage, "could not be decoded (not an image format OpenCV reads)"))
      << notImage;
  const std::string empty =
      messageOf<IoError>([&] { (void)readGrayImage(write("empty.jpg", {})); });
  EXPECT_TRUE(has(empty, "is empty (0 bytes)")) << empty;
}

TEST_F(ImageFile, WrittenImagesReadBackTheSame) {
  GrayImage img(37, 21);
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) img(x, y) = static_cast<std::uint8_t>(x * 7 + y * 3);
  }
  const fs::path p = dir_ / "written.png";
  writeGrayImage(p, view(img));
  EXPECT_TRUE(sameImage(readGrayImage(p), img));
  EXPECT_THROW(writeGrayImage(dir_ / "x.png", GrayView()), InvalidArgument);
  EXPECT_THROW(writeGrayImage(dir_ / "no" / "folder.png", view(img)), IoError);
}

TEST(ImageReadOptions, ValidateNamesTheFieldAndItsRange) {
  ImageReadOptions o;
  EXPECT_NO_THROW(o.validate());
  o.maxPixels = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.maxPixels = (std::int64_t{1} << 30) + 1;
  const std::string e = messageOf<InvalidArgument>([&] { o.validate(); });
  EXPECT_TRUE(has(e, "maxPixels 1073741825 must be in [1, 1073741824]")) << e;
  o.maxPixels = std::int64_t{1} << 30;
  EXPECT_NO_THROW(o.validate());
  o.maxFileBytes = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.maxFileBytes = std::uintmax_t{1} << 31;
  const std::string f = messageOf<InvalidArgument>([&] { o.validate(); });
  EXPECT_TRUE(has(f, "maxFileBytes 2147483648 must be in [1, 2147483647]")) << f;
  // The readers validate before touching anything.
  EXPECT_THROW((void)readGrayImage(test::dataFile("gravel.png"), o), InvalidArgument);
  EXPECT_THROW((void)decodeGrayImage(Bytes{1, 2}, "x", o), InvalidArgument);
}

}  // namespace
}  // namespace vsr::imageio
