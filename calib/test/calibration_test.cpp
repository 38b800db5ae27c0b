// SPDX-License-Identifier: GPL-2.0-or-later
// The twelve-target calibration end to end: the shipped capture set (data/calib/twelve-targets,
// rendered by the simulator's stereo cameras: `vsr-sim capture-calibration --scenario
// data/scenarios/misaligned_cameras.yaml --format jpg --jpeg-quality 75`), checked against the
// simulator's camera model; ranges at held-out distances rendered by the simulator too (other
// seed, other distances); the interim generator (vsr-make-captures); and the errors bad capture
// sets must give.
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
#include "vsrover/imageio/image_file.h"
#include "vsrover/sim/camera.h"
#include "vsrover/sim/capture.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/stereo/calibrate.h"
#include "vsrover/stereo/synthetic_captures.h"

namespace vsr {
namespace {
namespace fs = std::filesystem;

fs::path shipped() {
  return fs::path(VSR_SOURCE_DIR) / "data/calib/twelve-targets";
}

// The scenario whose cameras rendered the shipped set.
const sim::Scenario& scenario() {
  static const sim::Scenario s =
      sim::loadScenario(fs::path(VSR_SOURCE_DIR) / "data/scenarios/misaligned_cameras.yaml");
  return s;
}

// The capture options of the documented command (the scenario's seed, JPEG quality 75).
sim::CaptureOptions shippedCapture() {
  sim::CaptureOptions c;
  c.seed = scenario().seed;
  c.imageFormat = "jpg";
  c.jpegQuality = 75;
  return c;
}

// What the simulator's camera model says the calibration must find.
struct SimTruth {
  double rollDeg = 0.0;  // right camera about its optical axis
  double fB = 0.0;       // focal length (px) times baseline (m)
};

SimTruth simTruth() {
  const sim::StereoOptions& c = scenario().sim.cameras;
  const sim::CameraIntrinsics cam =
      sim::CameraIntrinsics::fromFov(c.width, c.height, c.hfovDeg, c.vfovDeg);
  return SimTruth{c.rightRollDeg, cam.px * c.baseline};
}

// The full-resolution preset the shipped twelve-targets-full.yaml was made with
// (data/calib/full-resolution-options.yaml): board t02 (moon texture) has 44 % strong DoG 4/8
// pixels, under the default 50 %.
RangeCorrelatorOptions fullResolution() {
  RangeCorrelatorOptions o = RangeCorrelatorOptions::fullResolution();
  o.texture.minStrongFraction = 0.4;
  return o;
}

// Range goal of the issue: 2 % at 2-5 m, 5 % at 5-10 m (beyond 10 m: reported, not a goal).
double goal(double z) {
  return z <= 5.0 ? 0.02 : 0.05;
}

const RangeFit& fitOf(const CalibrationResult& r, RangeModelKind k) {
  for (const RangeFit& f : r.fits) {
    if (f.model.kind() == k) return f;
  }
  throw std::runtime_error("model not fitted");
}

double meanAbsDiff(const GrayImage& a, const GrayImage& b) {
  double s = 0.0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) s += std::abs(double(a(x, y)) - double(b(x, y)));
  }
  return s / static_cast<double>(a.size().area());
}

TEST(ShippedSet, IsWhatTheSimulatorRendersWithTheDocumentedCommand) {
  const fs::path dir =
      fs::temp_directory_path() / ("vsr_shipped_rerender_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::vector<sim::CaptureTarget> t =
      sim::writeCaptureSet(dir, shippedCapture(), scenario().sim, scenario().dataPath);
  std::ifstream a(dir / "manifest.yaml");
  std::ifstream b(shipped() / "manifest.yaml");
  std::stringstream sa;
  std::stringstream sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str()) << "data/calib/twelve-targets is not the simulator's capture";
  ASSERT_EQ(t.size(), 13U);  // 12 boards from 2 to 12 m and one distant
  for (const sim::CaptureTarget& c : t) {
    // The same scene and noise; the rasteriser's code path may differ between machines.
    for (const std::string& f : {c.left, c.right}) {
      EXPECT_LT(meanAbsDiff(imageio::readGrayImage(dir / f), imageio::readGrayImage(shipped() / f)),
                0.5)
          << f;
    }
  }
  fs::remove_all(dir);
}

void checkShipped(const CalibrationResult& r, double rollTolDeg, double fbTol) {
  const SimTruth truth = simTruth();
  EXPECT_NEAR(truth.rollDeg, 0.3, 1e-12);  // the scenario the set documents
  EXPECT_NEAR(truth.fB, 0.25 * 320.0 / std::tan(14.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_TRUE(r.roll.estimated);
  EXPECT_NEAR(r.roll.deg, truth.rollDeg, rollTolDeg);
  const RangeModel& inv = r.calibration.model(RangeModelKind::kInverse);
  EXPECT_NEAR(inv.params()[0], truth.fB, fbTol * truth.fB);
  EXPECT_NEAR(inv.params()[1], 0.0, 0.5);  // parallel cameras: no disparity at infinity
  for (const SampleFit& s : fitOf(r, RangeModelKind::kInverse).report.samples) {
    if (s.distant) continue;
    ASSERT_TRUE(std::isfinite(s.looRelativeError)) << s.name << ": " << s.looNote;
    if (s.distance > 10.0) continue;
    EXPECT_LE(std::abs(s.looRelativeError), goal(s.distance))
        << s.name << " at " << s.distance << " m, inverse model, left out";
  }
  // Targets measured with the roll taken out line up within the vertical tolerance.
  for (const TargetMeasurement& t : r.targets)
    EXPECT_LT(std::abs(t.measurement.verticalOffset), 4.0) << t.name;
}

TEST(ShippedSet, CalibratesWithinTheGoalsLeavingEachTargetOut) {
  const CaptureSet set = loadCaptureSet(shipped());
  ASSERT_EQ(set.targets.size(), 13U);
  // The distant target is the simulator's far1, at 150 m.
  EXPECT_EQ(set.targets.back().name, "far1");
  EXPECT_GE(set.targets.back().distance, 50.0);
  const CalibrationResult r = calibrate(set);
  std::printf("%s", r.fullReport().c_str());
  checkShipped(r, 0.05, 0.01);
}

TEST(ShippedSet, CalibratesAtFullResolutionLeavingEachTargetOut) {
  CalibrationOptions o;
  o.correlator = fullResolution();
  const CalibrationResult r = calibrate(loadCaptureSet(shipped()), o);
  std::printf("%s", r.fullReport().c_str());
  EXPECT_EQ(r.calibration.settings.subsample, std::nullopt);
  checkShipped(r, 0.05, 0.005);
}

// Held-out distances rendered by the simulator with the shipped set's cameras (the scenario's),
// another seed (pixel offsets, sensor noise) and other distances: ten boards from 2.1 to 9.9 m,
// each between two of the shipped ones.
struct HeldOut {
  CaptureSet set;
  std::vector<GrayImage> left;
  std::vector<GrayImage> right;
  HeldOut() {
    const fs::path dir = fs::temp_directory_path() / ("vsr_held_out_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    sim::CaptureOptions c = shippedCapture();
    c.seed = 4242;
    c.targets = 10;
    c.nearest = 2.1;
    c.farthest = 9.9;
    c.distantTargets = 0;
    (void)sim::writeCaptureSet(dir, c, scenario().sim, scenario().dataPath);
    set = loadCaptureSet(dir);
    for (const CaptureTarget& t : set.targets) {
      left.push_back(imageio::readGrayImage(t.left));
      right.push_back(imageio::readGrayImage(t.right));
    }
    fs::remove_all(dir);
  }
};

void checkHeldOut(const CalibrationResult& r, const RangeCorrelatorOptions& used, const char* label,
                  bool assertGoals) {
  static const HeldOut held;
  ASSERT_EQ(held.set.targets.size(), 10U);
  RangeCorrelatorOptions o = used;
  r.calibration.apply(o, Size{640, 480});
  RangeCorrelator rc(o);
  std::printf("\nheld-out ranges, %s:\n| true m | inverse m | err %% | poly4 m | err %% |\n",
              label);
  for (std::size_t i = 0; i < held.set.targets.size(); ++i) {
    const CaptureTarget& t = held.set.targets[i];
    const double z = t.distance;  // the simulator's true distance
    const DisparityMeasurement m = rc.measure(view(held.left[i]), view(held.right[i]), *t.pixel);
    ASSERT_TRUE(m.valid) << t.name << ": " << m.reason;
    const RangeEstimate inv = r.calibration.range(m.disparity, RangeModelKind::kInverse);
    const RangeEstimate poly = r.calibration.range(m.disparity, RangeModelKind::kPoly4);
    ASSERT_TRUE(inv.valid) << inv.reason;
    const double ei = (inv.range - z) / z;
    const double ep = poly.valid ? (poly.range - z) / z : NAN;
    std::printf("| %6.2f | %9.3f | %+5.2f | %7.3f | %+5.2f |\n", z, inv.range, 100 * ei, poly.range,
                100 * ep);
    if (assertGoals) {
      EXPECT_LE(std::abs(ei), goal(z)) << t.name << " at " << z << " m";
      // The reported sigma is of the right size: the error is within 4 sigma (plus 0.5 %).
      EXPECT_LE(std::abs(inv.range - z), 4.0 * inv.sigma + 0.005 * z)
          << t.name << " sigma " << inv.sigma;
      ASSERT_TRUE(poly.valid) << poly.reason;
      EXPECT_LE(std::abs(ep), 0.05) << "poly4 at " << z << " m";
    }
  }
}

TEST(ShippedSet, RangesHeldOutDistancesWithinTheGoals) {
  const CalibrationResult r = calibrate(loadCaptureSet(shipped()));
  checkHeldOut(r, RangeCorrelatorOptions{}, "128x120 (the paper's)", true);
}

TEST(ShippedSet, FullResolutionCalibrationRangesHeldOutDistances) {
  CalibrationOptions o;
  o.correlator = fullResolution();
  const CalibrationResult r = calibrate(loadCaptureSet(shipped()), o);
  std::printf("%s", r.briefReport().c_str());
  EXPECT_EQ(r.calibration.settings.subsample, std::nullopt);
  checkHeldOut(r, o.correlator, "full resolution, 48x48", true);
}

// The interim generator (vsr-make-captures): real-texture boards placed by the pinhole stereo
// relation, for capture sets with exactly known disparities.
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
  const auto b = manifest_.find("  - name: far1");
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
  rewrite("pixel: [700, 100]", "pixel: [90, 400]");  // ground sloping away, no board there
  const std::string e = error();
  EXPECT_NE(e.find("target 't04'"), std::string::npos) << e;
  EXPECT_NE(e.find("no valid disparity"), std::string::npos) << e;
}

TEST_F(BadCaptures, RollAtTheEndOfTheSearchRangeIsWarned) {
  CalibrationOptions o;
  o.roll.rangeDeg = 0.15;  // the true roll is 0.3 deg (the simulator's right camera)
  o.roll.stepDeg = 0.05;
  o.roll.fitWindowDeg = 0.1;
  ASSERT_GT(simTruth().rollDeg, o.roll.rangeDeg);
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
