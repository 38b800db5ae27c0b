// SPDX-License-Identifier: GPL-2.0-or-later
// The twelve-target calibration end to end: the shipped capture set (data/calib/twelve-targets,
// made by vsr-make-captures with its defaults), ranges at held-out distances rendered by the
// same generator, and the errors bad capture sets must give.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/stereo/calibrate.h"
#include "vsrover_calib/synthetic_captures.h"

namespace vsr {
namespace {
namespace fs = std::filesystem;

fs::path shipped() {
  return fs::path(VSR_SOURCE_DIR) / "data/calib/twelve-targets";
}

// Range goal of the issue: 2 % at 2-5 m, 5 % at 5-10 m.
double goal(double z) {
  return z <= 5.0 ? 0.02 : 0.05;
}

const RangeFit& fitOf(const CalibrationResult& r, RangeModelKind k) {
  for (const RangeFit& f : r.fits) {
    if (f.model.kind() == k) return f;
  }
  throw std::runtime_error("model not fitted");
}

TEST(ShippedSet, CalibratesWithinTheGoalsLeavingEachTargetOut) {
  const CaptureSet set = loadCaptureSet(shipped());
  ASSERT_EQ(set.targets.size(), 12U);
  const CalibrationResult r = calibrate(set);
  std::printf("%s", r.fullReport().c_str());
  EXPECT_TRUE(r.warnings.empty());
  // The generator's defaults: roll 0.6 deg, d0 = 1 px, f * B = 320.86 px m.
  const calib::SynthCamera cam;
  EXPECT_NEAR(r.roll.deg, cam.rollDeg, 0.15);
  const RangeModel& inv = r.calibration.model(RangeModelKind::kInverse);
  EXPECT_NEAR(inv.params()[0], cam.focalPx() * cam.baselineM, 0.01 * cam.focalPx() * cam.baselineM);
  EXPECT_NEAR(inv.params()[1], cam.distantDisparityPx, 0.5);
  for (const SampleFit& s : fitOf(r, RangeModelKind::kInverse).report.samples) {
    if (s.distant) continue;
    ASSERT_TRUE(std::isfinite(s.looRelativeError)) << s.name << ": " << s.looNote;
    EXPECT_LE(std::abs(s.looRelativeError), goal(s.distance))
        << s.name << " at " << s.distance << " m, inverse model, left out";
  }
  // Targets measured with the roll taken out line up within the vertical tolerance.
  for (const TargetMeasurement& t : r.targets)
    EXPECT_LT(std::abs(t.measurement.verticalOffset), 4.0) << t.name;
}

// Held-out distances rendered like the shipped set (same cameras, other textures crops and noise).
struct HeldOut {
  std::vector<calib::SynthTarget> targets;
  HeldOut() {
    calib::SynthOptions o;
    o.distances = {2.2, 2.7, 3.3, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5};
    o.seed = 4242;
    targets = calib::renderTargets(o);
  }
};

void checkHeldOut(const CalibrationResult& r, const RangeCorrelatorOptions& used, const char* label,
                  bool assertGoals) {
  static const HeldOut held;
  RangeCorrelatorOptions o = used;
  r.calibration.apply(o, Size{640, 480});
  RangeCorrelator rc(o);
  std::printf("\nheld-out ranges, %s:\n| true m | inverse m | err %% | poly4 m | err %% |\n",
              label);
  for (const calib::SynthTarget& t : held.targets) {
    const DisparityMeasurement m = rc.measure(view(t.left), view(t.right), t.pixel);
    ASSERT_TRUE(m.valid) << t.name << ": " << m.reason;
    const RangeEstimate inv = r.calibration.range(m.disparity, RangeModelKind::kInverse);
    const RangeEstimate poly = r.calibration.range(m.disparity, RangeModelKind::kPoly4);
    ASSERT_TRUE(inv.valid) << inv.reason;
    const double ei = (inv.range - t.trueDistance) / t.trueDistance;
    const double ep = poly.valid ? (poly.range - t.trueDistance) / t.trueDistance : NAN;
    std::printf("| %6.2f | %9.3f | %+5.2f | %7.3f | %+5.2f |\n", t.trueDistance, inv.range,
                100 * ei, poly.range, 100 * ep);
    if (assertGoals) {
      EXPECT_LE(std::abs(ei), goal(t.trueDistance)) << t.name << " at " << t.trueDistance << " m";
      // The reported sigma is of the right size: the error is within 4 sigma (plus 0.5 %).
      EXPECT_LE(std::abs(inv.range - t.trueDistance), 4.0 * inv.sigma + 0.005 * t.trueDistance)
          << t.name << " sigma " << inv.sigma;
      ASSERT_TRUE(poly.valid) << poly.reason;
      EXPECT_LE(std::abs(ep), 0.05) << "poly4 at " << t.trueDistance << " m";
    }
  }
}

TEST(ShippedSet, RangesHeldOutDistancesWithinTheGoals) {
  const CalibrationResult r = calibrate(loadCaptureSet(shipped()));
  checkHeldOut(r, RangeCorrelatorOptions{}, "128x120 (the paper's)", true);
}

TEST(ShippedSet, FullResolutionCalibrationRangesHeldOutDistances) {
  CalibrationOptions o;
  o.correlator = RangeCorrelatorOptions::fullResolution();
  const CalibrationResult r = calibrate(loadCaptureSet(shipped()), o);
  std::printf("%s", r.briefReport().c_str());
  EXPECT_EQ(r.calibration.settings.subsample, std::nullopt);
  checkHeldOut(r, o.correlator, "full resolution, 48x48", true);
}

TEST(Generator, PlacesTargetsByThePinholeStereoRelation) {
  calib::SynthOptions o;
  o.distances = {2.0, 5.0, 10.0, std::numeric_limits<double>::infinity()};
  o.camera.rollDeg = 0.0;  // measure the pure displacement
  o.camera.verticalOffsetPx = 0.0;
  o.noiseSigma = 0.5;
  const std::vector<calib::SynthTarget> t = calib::renderTargets(o);
  ASSERT_EQ(t.size(), 4U);
  EXPECT_NEAR(o.camera.focalPx(), 320.0 / std::tan(14.0 * std::numbers::pi / 180.0), 1e-9);
  RangeCorrelator rc(RangeCorrelatorOptions::fullResolution());
  for (const calib::SynthTarget& s : t) {
    EXPECT_NEAR(s.trueDisparity, o.camera.focalPx() * 0.25 / s.trueDistance + 1.0, 1e-9);
    const DisparityMeasurement m = rc.measure(view(s.left), view(s.right), s.pixel);
    ASSERT_TRUE(m.valid) << s.name << ": " << m.reason;
    EXPECT_NEAR(m.disparity, s.trueDisparity, 0.15) << s.name;
    EXPECT_NEAR(m.verticalOffset, 0.0, 0.15) << s.name;
    if (std::isfinite(s.trueDistance)) {
      EXPECT_NEAR(s.measuredDistance, s.trueDistance, 0.01 * s.trueDistance);
    }
  }
}

TEST(Generator, RegionTargetsCalibrateToo) {
  const fs::path dir = fs::temp_directory_path() / "vsr_generator_regions";
  fs::remove_all(dir);
  calib::SynthOptions o;
  o.writePixels = false;
  o.seed = 11;
  (void)calib::writeCaptureSet(dir, o, "regions");
  const CaptureSet set = loadCaptureSet(dir);
  ASSERT_EQ(set.targets.size(), 12U);
  EXPECT_TRUE(set.targets[0].region.has_value());
  const CalibrationResult r = calibrate(set);
  fs::remove_all(dir);
  for (const TargetMeasurement& t : r.targets) EXPECT_TRUE(t.fromRegion);
  EXPECT_LT(fitOf(r, RangeModelKind::kInverse).report.looMaxRelative, 0.05);
}

// A scratch copy of the shipped set whose manifest a test rewrites.
class BadCaptures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("vsr_bad_captures_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& e : fs::directory_iterator(shipped()))
      fs::copy_file(e.path(), dir_ / e.path().filename());
    std::ifstream in(dir_ / "manifest.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    manifest_ = ss.str();
  }
  void TearDown() override { fs::remove_all(dir_); }
  void rewrite(const std::string& from, const std::string& to) {
    const auto p = manifest_.find(from);
    ASSERT_NE(p, std::string::npos) << from;
    manifest_.replace(p, from.size(), to);
    std::ofstream(dir_ / "manifest.yaml") << manifest_;
  }
  std::string error(const CalibrationOptions& o = {}) {
    try {
      (void)calibrate(loadCaptureSet(dir_), o);
    } catch (const Exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  std::string manifest_;
};

TEST_F(BadCaptures, TooFewTargetsForTheModelAndAWarningUnderTwelve) {
  // Keep t01..t04 and the distant target.
  const auto a = manifest_.find("  - name: t05");
  const auto b = manifest_.find("  - name: far");
  manifest_.erase(a, b - a);
  std::ofstream(dir_ / "manifest.yaml") << manifest_;
  EXPECT_NE(error().find("too few targets for the poly4 model: 4 finite-range"), std::string::npos)
      << error();
  CalibrationOptions inverseOnly;
  inverseOnly.models = {RangeModelKind::kInverse};
  const CalibrationResult r = calibrate(loadCaptureSet(dir_), inverseOnly);
  ASSERT_EQ(r.warnings.size(), 1U);
  EXPECT_NE(r.warnings[0].find("only 5 targets"), std::string::npos) << r.warnings[0];
}

TEST_F(BadCaptures, DuplicateDistances) {
  const auto line = [&](const std::string& name) {
    const auto p = manifest_.find("distance_m:", manifest_.find("name: " + name));
    return manifest_.substr(p, manifest_.find('\n', p) - p);
  };
  const std::string t2 = line("t02");
  rewrite(line("t03"), t2);
  const std::string e = error();
  EXPECT_NE(e.find("same distance"), std::string::npos) << e;
  EXPECT_NE(e.find("t03"), std::string::npos) << e;
}

TEST_F(BadCaptures, DisparitiesThatDoNotDecreaseWithDistance) {
  rewrite("left: t02_left.jpg\n    right: t02_right.jpg",
          "left: t09_left.jpg\n    right: t09_right.jpg");
  // t02's pixel now points at t09's board only if they overlap; use t09's pixel as well.
  const auto p9 = manifest_.find("pixel:", manifest_.find("name: t09"));
  const std::string pix9 = manifest_.substr(p9, manifest_.find('\n', p9) - p9);
  const auto p2 = manifest_.find("pixel:", manifest_.find("name: t02"));
  rewrite(manifest_.substr(p2, manifest_.find('\n', p2) - p2), pix9);
  const std::string e = error();
  EXPECT_NE(e.find("does not decrease with distance"), std::string::npos) << e;
}

TEST_F(BadCaptures, UnreadableImage) {
  std::ofstream(dir_ / "t05_left.jpg") << "not an image";
  const std::string e = error();
  EXPECT_NE(e.find("t05_left.jpg"), std::string::npos) << e;
  fs::remove(dir_ / "t06_right.jpg");
  std::ofstream(dir_ / "t05_left.jpg.bak");
}

TEST_F(BadCaptures, ImageSizeDiffersFromTheManifest) {
  rewrite("image_size: [640, 480]", "image_size: [640, 481]");
  const std::string e = error();
  EXPECT_NE(e.find("640x481"), std::string::npos) << e;
}

TEST_F(BadCaptures, TargetPixelOutsideTheImageOrOnBlankGround) {
  const auto p = manifest_.find("pixel:", manifest_.find("name: t04"));
  const std::string pix = manifest_.substr(p, manifest_.find('\n', p) - p);
  rewrite(pix, "pixel: [700, 100]");
  EXPECT_NE(error().find("outside the 640x480 image"), std::string::npos) << error();
  rewrite("pixel: [700, 100]", "pixel: [90, 400]");  // the blank haze, no board there
  const std::string e = error();
  EXPECT_NE(e.find("target 't04'"), std::string::npos) << e;
  EXPECT_NE(e.find("no valid disparity"), std::string::npos) << e;
}

TEST_F(BadCaptures, RollAtTheEndOfTheSearchRangeIsWarned) {
  CalibrationOptions o;
  o.roll.rangeDeg = 0.3;  // the true roll is 0.6 deg
  o.roll.fitWindowDeg = 0.3;
  const CalibrationResult r = calibrate(loadCaptureSet(dir_), o);
  bool warned = false;
  for (const std::string& w : r.warnings)
    warned = warned || w.find("end of the searched") != std::string::npos;
  EXPECT_TRUE(warned) << r.roll.briefReport();
}

TEST_F(BadCaptures, MalformedManifest) {
  rewrite("targets:", "targets: [");
  EXPECT_NE(error().find("not valid YAML"), std::string::npos) << error();
}

}  // namespace
}  // namespace vsr
