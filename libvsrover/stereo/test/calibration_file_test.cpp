// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/stereo/calibration.h"
#include "vsrover/stereo/range_fit.h"
#include "vsrover_test/file_size_limit.h"

namespace vsr {
namespace {

StereoCalibration sample() {
  std::vector<RangeSample> s;
  for (double z : {2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0}) {
    s.push_back(
        RangeSample{"t" + std::to_string(s.size()), 320.0 / z + 1.0 + 0.05 * std::sin(z * 7), z});
  }
  s.push_back(RangeSample{"far", 1.02, INFINITY});
  StereoCalibration c;
  c.settings =
      CalibrationSettings{Size{640, 480}, Size{128, 120}, DogOptions{10, 14}, Size{32, 32}};
  c.rollDeg = 0.61;
  c.inverse = fitRangeModel(RangeModelKind::kInverse, s).model;
  c.poly4 = fitRangeModel(RangeModelKind::kPoly4, s).model;
  c.createdBy = "test";
  c.reportYaml = "note: informative\n";
  return c;
}

std::string errorOf(const std::string& text) {
  try {
    (void)StereoCalibration::parse(text, "c.yaml");
  } catch (const Exception& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrationFile, RoundTripsModelsRollAndSettings) {
  const StereoCalibration c = sample();
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / "vsr_calibration_test.yaml";
  c.save(f);
  const StereoCalibration r = StereoCalibration::load(f);
  std::filesystem::remove(f);
  EXPECT_EQ(r.settings, c.settings);
  EXPECT_DOUBLE_EQ(r.rollDeg, 0.61);
  ASSERT_TRUE(r.inverse && r.poly4);
  int validPoly = 0;
  for (double d : {5.0, 33.0, 80.0, 150.0}) {
    validPoly += c.range(d, RangeModelKind::kPoly4).valid ? 1 : 0;
    const RangeEstimate a = c.range(d);
    const RangeEstimate b = r.range(d);
    EXPECT_EQ(a.status, b.status);
    EXPECT_NEAR(a.range, b.range, 1e-9 * std::max(1.0, a.range));
    EXPECT_NEAR(a.sigma, b.sigma, 1e-9);
    const RangeEstimate pa = c.range(d, RangeModelKind::kPoly4);
    const RangeEstimate pb = r.range(d, RangeModelKind::kPoly4);
    EXPECT_EQ(pa.status, pb.status);
    if (pa.valid) {
      EXPECT_NEAR(pa.range, pb.range, 1e-9 * pa.range);
    }
  }
  EXPECT_EQ(validPoly, 3);  // d = 5 px lies beyond the polynomial's finite-range targets
  EXPECT_EQ(r.preferred, RangeModelKind::kInverse);
  EXPECT_NE(r.reportYaml.find("informative"), std::string::npos);
}

std::string contents(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// save() replaces the file atomically: a write that fails midway (a file-size limit stands for a
// full disk) is an IoError and leaves the old calibration whole, with no temporary file beside.
TEST(CalibrationFile, AFailedSaveLeavesTheOldFileWhole) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "vsr_calibration_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path f = dir / "calib.yaml";
  const std::string old = "# an older calibration\n";
  { std::ofstream(f) << old; }
  {
    const vsr::test::FileSizeLimit limit(64);  // the new file is some kilobytes
    EXPECT_THROW(sample().save(f), IoError);
  }
  EXPECT_EQ(contents(f), old);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1U);
  sample().save(f);  // without the limit it replaces the old file
  EXPECT_EQ(StereoCalibration::load(f).rollDeg, 0.61);
  std::filesystem::remove_all(dir);
}

TEST(CalibrationFile, RefusesOtherSettings) {
  const StereoCalibration c = sample();
  RangeCorrelatorOptions o;  // 128x120, 10/14, 32x32: the same
  EXPECT_NO_THROW(c.apply(o, Size{640, 480}));
  EXPECT_DOUBLE_EQ(o.rollDeg, 0.61);
  const auto refused = [&](RangeCorrelatorOptions bad, Size size, const std::string& field) {
    try {
      c.apply(bad, size);
      ADD_FAILURE() << "accepted other " << field;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  RangeCorrelatorOptions full = o;
  full.frontEnd.subsample = std::nullopt;
  refused(full, Size{640, 480}, "subsample 128x120 in the calibration but none in use");
  RangeCorrelatorOptions dog = o;
  dog.frontEnd.dog = DogOptions{8, 12};
  refused(dog, Size{640, 480}, "DoG windows 10/14");
  RangeCorrelatorOptions t = o;
  t.templateSize = Size{24, 24};
  refused(t, Size{640, 480}, "template size");
  refused(o, Size{1280, 960}, "image size 640x480");
}

TEST(CalibrationFile, MalformedFilesGiveConfigErrors) {
  const std::string good = sample().toYaml();
  EXPECT_EQ(errorOf(good), "");
  EXPECT_NE(errorOf("format: vsrover-stereo-calibration\nversion: [").find("not valid YAML"),
            std::string::npos);
  std::string v = good;
  v.replace(v.find("version: 1"), 10, "version: 7");
  EXPECT_NE(errorOf(v).find("this build reads versions 1..1"), std::string::npos) << errorOf(v);
  std::string fmt = good;
  fmt.replace(fmt.find("vsrover-stereo-calibration"), 26, "something-else");
  EXPECT_NE(errorOf(fmt).find("format"), std::string::npos);
  std::string noRoll = good;
  noRoll.replace(noRoll.find("roll_deg"), 8, "rol_deg");
  EXPECT_NE(errorOf(noRoll).find("unknown field 'rol_deg'"), std::string::npos) << errorOf(noRoll);
  std::string nan = good;
  const auto p = nan.find("roll_deg: ");
  nan.replace(p, nan.find('\n', p) - p, "roll_deg: .nan");
  EXPECT_NE(errorOf(nan).find("finite"), std::string::npos) << errorOf(nan);
  // A model that is not monotonic (negative a) is refused at load.
  std::string bad = good;
  const auto q = bad.find("params: [", bad.find("inverse:"));
  bad.replace(q, 9, "params: [-");
  EXPECT_NE(errorOf(bad).find("not a usable range model"), std::string::npos) << errorOf(bad);
  EXPECT_THROW((void)StereoCalibration::load("/nonexistent/calib.yaml"), IoError);
}

}  // namespace
}  // namespace vsr
