// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpTrackingException.h>

#include <gtest/gtest.h>

#include "scene.h"

#include "vsrover/core/error.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/track/search_pattern.h"
#include "vsrover/track/sign_correlation_tracker.h"

namespace vsr {
namespace {

double err(const TrackResult& r, Point2d truth) {
  return std::hypot(r.position.x - truth.x, r.position.y - truth.y);
}

vpImage<unsigned char> toVisp(const cv::Mat& m) {
  vpImage<unsigned char> I(static_cast<unsigned>(m.rows), static_cast<unsigned>(m.cols));
  for (int y = 0; y < m.rows; ++y) {
    std::copy(m.ptr<std::uint8_t>(y), m.ptr<std::uint8_t>(y) + m.cols, I[static_cast<unsigned>(y)]);
  }
  return I;
}

const Point2d kCentre{322.4, 238.7};

TEST(Tracker, RefusesAPatchWithoutTexture) {
  cv::Mat flat(480, 640, CV_8UC1, cv::Scalar(120));
  // A gentle ramp has no DoG texture either.
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x)
      flat.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(60 + x / 8);
  }
  vsrSignCorrelationTracker t;
  try {
    t.initTracking(view(flat), kCentre);
    FAIL() << "designation of a blank patch was accepted";
  } catch (const InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("texture"), std::string::npos) << msg;
    EXPECT_NE(msg.find("322.4"), std::string::npos) << msg;
  }
  EXPECT_EQ(t.getState(), TrackState::kIdle);
}

TEST(Tracker, RefusesPointsTooCloseToTheBorderAndNamesTheAllowedRegion) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  vsrSignCorrelationTracker t;
  try {
    t.initTracking(view(frame), Point2d{20.0, 240.0});
    FAIL() << "accepted";
  } catch (const SizeError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("designate inside"), std::string::npos) << msg;
  }
  EXPECT_THROW(t.initTracking(view(frame), Point2d{700.0, 240.0}), SizeError);
}

TEST(Tracker, ProgrammingErrorsThrow) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  vsrSignCorrelationTracker t;
  EXPECT_THROW((void)t.trackFrame(view(frame)), InvalidArgument);
  t.initTracking(view(frame), kCentre);
  cv::Mat small;
  cv::resize(frame, small, cv::Size(320, 240));
  EXPECT_THROW((void)t.trackFrame(view(small)), SizeError);
  EXPECT_THROW(t.setDepth(-1.0), InvalidArgument);
  EXPECT_THROW(t.setScaleHint(0.0), InvalidArgument);
  TrackerOptions bad;
  bad.loss.lossCount = 0;
  EXPECT_THROW(vsrSignCorrelationTracker{bad}, InvalidArgument);
}

TEST(Tracker, FollowsPanAndTiltToAFractionOfAPixel) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  for (const std::string preset : {"default", "paper"}) {
    vsrSignCorrelationTracker t(TrackerOptions::preset(preset));
    t.initTracking(view(frame), kCentre);
    double worst = 0.0;
    for (int k = 1; k <= 12; ++k) {
      test::Motion m;
      m.dx = 3.3 * k;
      m.dy = -2.1 * k;
      m.noiseSigma = 2.0;
      m.seed = static_cast<std::uint64_t>(k);
      const TrackResult r = t.trackFrame(view(test::warp(frame, m)));
      EXPECT_TRUE(r.state == TrackState::kTracking)
          << preset << " frame " << k << ": " << trackStateName(r.state);
      worst = std::max(worst, err(r, Point2d{kCentre.x + m.dx, kCentre.y + m.dy}));
    }
    EXPECT_LT(worst, preset == "default" ? 0.5 : 1.5) << preset;
  }
}

TEST(Tracker, NormalisedCoordinatesAndDepthLikeVpPoint) {
  const cv::Mat frame = test::sceneFrame("grass.png");
  const vpImage<unsigned char> I = toVisp(frame);
  vsrSignCorrelationTracker t;
  t.initTracking(I, vpImagePoint(kCentre.y, kCentre.x));
  EXPECT_FALSE(t.hasCameraParameters());
  EXPECT_DOUBLE_EQ(t.p[0], 0.0);
  EXPECT_DOUBLE_EQ(t.p[2], 1.0);
  const vpCameraParameters cam(600.0, 620.0, 310.0, 245.0);
  t.setCameraParameters(cam);
  EXPECT_NEAR(t.p[0], (kCentre.x - 310.0) / 600.0, 1e-12);
  EXPECT_NEAR(t.p[1], (kCentre.y - 245.0) / 620.0, 1e-12);
  EXPECT_DOUBLE_EQ(t.p[2], 1.0);
  EXPECT_FALSE(t.cPAvailable);
  t.setDepth(4.0);
  EXPECT_TRUE(t.cPAvailable);
  EXPECT_NEAR(t.cP[2], 4.0, 1e-12);
  EXPECT_NEAR(t.cP[0], 4.0 * t.p[0], 1e-12);
  const vpImagePoint cog = t.getCog();
  EXPECT_DOUBLE_EQ(cog.get_j(), kCentre.x);
  EXPECT_DOUBLE_EQ(cog.get_i(), kCentre.y);
}

TEST(Tracker, LossIsAStateAndAVispException) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  const cv::Mat other = test::sceneFrame("brick.png");
  const TrackerOptions o;
  {
    vsrSignCorrelationTracker t(o);
    t.initTracking(view(frame), kCentre);
    TrackResult r;
    for (int k = 1; k <= o.loss.lossCount; ++k) {
      r = t.trackFrame(view(other));  // the feature is gone: no exception here
      if (k < o.loss.lossCount) {
        EXPECT_EQ(r.state, TrackState::kWeak) << k;
      }
      EXPECT_EQ(r.misses, k);
    }
    EXPECT_EQ(r.state, TrackState::kLost);
    r = t.trackFrame(view(other));
    EXPECT_EQ(r.state, TrackState::kSearching);
    // The feature comes back: whole-image search re-acquires it where it is now.
    test::Motion m;
    m.dx = -60.0;
    m.dy = 35.0;
    r = t.trackFrame(view(test::warp(frame, m)));
    EXPECT_EQ(r.state, TrackState::kTracking);
    EXPECT_LT(err(r, Point2d{kCentre.x - 60.0, kCentre.y + 35.0}), 1.0);
  }
  {
    vsrSignCorrelationTracker t(o);
    t.initTracking(toVisp(frame), vpImagePoint(kCentre.y, kCentre.x));
    const vpImage<unsigned char> O = toVisp(other);
    int thrown = 0;
    for (int k = 1; k <= o.loss.lossCount + 1; ++k) {
      try {
        t.track(O);
      } catch (const vpTrackingException& e) {
        EXPECT_EQ(e.getCode(), vpTrackingException::featureLostError);
        ++thrown;
      }
    }
    EXPECT_EQ(thrown, 2);  // the cycle it was lost and the next (searching)
  }
}

TEST(Tracker, ExpandingSearchPatternMovesWithTheMotionHints) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  const cv::Mat other = test::sceneFrame("moon.png");
  TrackerOptions o;
  o.loss.pattern.dwellCycles = 2;
  vsrSignCorrelationTracker t(o);
  t.initTracking(view(frame), kCentre);
  for (int k = 0; k < o.loss.lossCount; ++k) (void)t.trackFrame(view(other));
  ASSERT_EQ(t.getState(), TrackState::kLost);
  const vpImagePoint lostAt = t.getSearchTarget();
  EXPECT_EQ(t.getSearchStep(), 0);
  std::vector<int> steps;
  for (int k = 0; k < 6; ++k) {
    (void)t.trackFrame(view(other));
    steps.push_back(t.getSearchStep());
  }
  EXPECT_EQ(steps, (std::vector<int>{0, 1, 1, 2, 2, 3}));
  // The target of step 3 is offset from where it was lost by the pattern (in image fractions).
  const vpImagePoint target = t.getSearchTarget();
  EXPECT_GT(std::hypot(target.get_j() - lostAt.get_j(), target.get_i() - lostAt.get_i()), 100.0);
  // The head turns: the motion hint moves the last known position, and the target with it.
  t.setMotionHint(-50.0, 20.0);
  (void)t.trackFrame(view(other));
  const vpImagePoint moved = t.getSearchTarget();
  const SearchPattern pattern(o.loss.pattern);
  const Point2d off = pattern.pixelOffset(t.getSearchStep(), Size{640, 480});
  EXPECT_NEAR(moved.get_j(), lostAt.get_j() - 50.0 + off.x, 1e-6);
  EXPECT_NEAR(moved.get_i(), lostAt.get_i() + 20.0 + off.y, 1e-6);
}

TEST(Tracker, RollJoltIsFollowedByTheRollBankButBreaksThePaperTracker) {
  const cv::Mat frame = test::sceneFrame("grass.png");
  double defaultScore = 0.0;
  double paperScore = 0.0;
  for (const std::string preset : {"default", "paper"}) {
    vsrSignCorrelationTracker t(TrackerOptions::preset(preset));
    t.initTracking(view(frame), kCentre);
    TrackResult r;
    for (int k = 1; k <= 3; ++k) {
      test::Motion m;
      m.dx = 2.0 * k;
      m.noiseSigma = 2.0;
      m.seed = static_cast<std::uint64_t>(k);
      r = t.trackFrame(view(test::warp(frame, m)));
    }
    // A wheel climbs a rock: 8 deg of roll about the image centre.
    test::Motion m;
    m.dx = 8.0;
    m.rollDeg = 8.0;
    m.cx = 320.0;
    m.cy = 240.0;
    m.noiseSigma = 2.0;
    const Point2d truth = [&] {
      const cv::Point2d q = test::apply(m, cv::Point2d(kCentre.x, kCentre.y));
      return Point2d{q.x, q.y};
    }();
    r = t.trackFrame(view(test::warp(frame, m)));
    r = t.trackFrame(view(test::warp(frame, m)));
    if (preset == "default") {
      defaultScore = r.score;
      EXPECT_EQ(r.state, TrackState::kTracking);
      EXPECT_LT(err(r, truth), 1.0);
      EXPECT_NEAR(r.rollDeg, 8.0, 1.5);
    } else {
      paperScore = r.score;
    }
  }
  EXPECT_GT(defaultScore, paperScore + 0.05);
}

TEST(Tracker, RollHintFromTheChassisAvoidsTheBankSearch) {
  const cv::Mat frame = test::sceneFrame("grass.png");
  vsrSignCorrelationTracker t;
  t.initTracking(view(frame), kCentre);
  test::Motion m;
  m.rollDeg = -7.0;
  m.cx = kCentre.x;
  m.cy = kCentre.y;
  t.setRollHint(-7.0);
  const TrackResult r = t.trackFrame(view(test::warp(frame, m)));
  EXPECT_FALSE(r.bankSearched);
  EXPECT_DOUBLE_EQ(r.rollDeg, -7.0);
  EXPECT_GT(r.score, 0.85);
  EXPECT_LT(err(r, kCentre), 0.7);
}

TEST(Tracker, ApproachScaleIsEstimatedOrTakenFromRange) {
  const cv::Mat frame = test::sceneFrame("moon.png");
  vsrSignCorrelationTracker t;
  t.initTracking(view(frame), kCentre);
  TrackResult r;
  double scale = 1.0;
  double worst = 0.0;
  for (int k = 1; k <= 24; ++k) {
    scale *= 1.03;  // 2x over the sequence
    test::Motion m;
    m.scale = scale;
    m.cx = kCentre.x;
    m.cy = kCentre.y;
    m.dx = 0.8 * k;
    m.noiseSigma = 2.0;
    m.seed = static_cast<std::uint64_t>(k);
    r = t.trackFrame(view(test::warp(frame, m)));
    ASSERT_NE(r.state, TrackState::kLost) << "frame " << k;
    worst = std::max(worst, err(r, Point2d{kCentre.x + m.dx, kCentre.y}));
  }
  EXPECT_LT(worst, 2.0);
  EXPECT_NEAR(r.scale / scale, 1.0, 0.08) << "estimated " << r.scale << " true " << scale;

  // With stereo range: depth at designation, then half the depth = twice the size.
  vsrSignCorrelationTracker s;
  s.setDepth(10.0);
  s.initTracking(view(frame), kCentre);
  s.setDepth(5.0);
  test::Motion m;
  m.scale = 2.0;
  m.cx = kCentre.x;
  m.cy = kCentre.y;
  const TrackResult rs = s.trackFrame(view(test::warp(frame, m)));
  EXPECT_DOUBLE_EQ(rs.scale, 2.0);
  EXPECT_EQ(rs.state, TrackState::kTracking);
  EXPECT_LT(err(rs, kCentre), 1.0);
}

TEST(Tracker, AnchoredRefreshDoesNotIntegrateErrors) {
  // Refresh every cycle (the worst case for drift), small motions and noise.
  const cv::Mat frame = test::sceneFrame("gravel.png");
  double finalError[2] = {0.0, 0.0};
  for (int anchored = 0; anchored < 2; ++anchored) {
    TrackerOptions o;
    o.refresh.policy = RefreshPolicy::kEveryN;
    o.refresh.everyN = 1;
    o.refresh.anchored = anchored == 1;
    o.foveal.enabled = false;  // coarse only: 5x4-pixel cells make drift visible
    vsrSignCorrelationTracker t(o);
    t.initTracking(view(frame), kCentre);
    TrackResult r;
    test::Motion m;
    for (int k = 1; k <= 40; ++k) {
      m.dx = 0.37 * k;
      m.dy = 0.23 * k;
      m.noiseSigma = 6.0;
      m.seed = static_cast<std::uint64_t>(100 + k);
      r = t.trackFrame(view(test::warp(frame, m)));
    }
    finalError[anchored] = err(r, Point2d{kCentre.x + m.dx, kCentre.y + m.dy});
  }
  EXPECT_LT(finalError[1], 1.0) << "anchored";
  EXPECT_LT(finalError[1], finalError[0])
      << "anchored " << finalError[1] << " vs chained " << finalError[0];
}

TEST(Tracker, AmbiguousWholeImagePeaksAreRejectedNotJumpedTo) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  vsrSignCorrelationTracker t;
  t.initTracking(view(frame), kCentre);
  // The feature is covered (a different texture over it) and two copies of it appear far away.
  cv::Mat f = test::sceneFrame("grass.png");
  const cv::Rect patch(static_cast<int>(kCentre.x) - 90, static_cast<int>(kCentre.y) - 75, 180,
                       150);
  frame(patch).copyTo(f(cv::Rect(60, 20, 180, 150)));
  frame(patch).copyTo(f(cv::Rect(400, 310, 180, 150)));
  const TrackResult r = t.trackFrame(view(f));
  EXPECT_TRUE(r.wholeImageSearched);
  EXPECT_EQ(r.level, TrackLevel::kNone);  // a miss, not a jump
  EXPECT_EQ(r.misses, 1);
  EXPECT_LT(err(r, kCentre), 1e-9);  // coasting on the prediction
  // The paper's tracker jumps to one of the copies.
  vsrSignCorrelationTracker p(TrackerOptions::paper());
  p.initTracking(view(frame), kCentre);
  const TrackResult rp = p.trackFrame(view(f));
  EXPECT_GT(err(rp, kCentre), 100.0);
  EXPECT_NE(rp.level, TrackLevel::kNone);
}

TEST(Tracker, FovealResolutionIsTheFinestWithTexture) {
  // Gravel has texture at full resolution; the smooth moon does not, and gets a coarser foveal
  // level (still finer than the 5x4 coarse pixels) instead of none.
  vsrSignCorrelationTracker g;
  g.initTracking(view(test::sceneFrame("gravel.png")), kCentre);
  EXPECT_TRUE(g.getDesignation().fovealActive);
  EXPECT_DOUBLE_EQ(g.getDesignation().fovealPixel, 1.0);
  vsrSignCorrelationTracker m;
  m.initTracking(view(test::sceneFrame("moon.png")), kCentre);
  const DesignationReport& d = m.getDesignation();
  EXPECT_GT(d.fovealPixel, 1.0) << d.fovealReason;
  EXPECT_LT(d.fovealPixel, 4.0);
  TrackerOptions fixed;
  fixed.foveal.followScale = false;
  vsrSignCorrelationTracker f(fixed);
  f.initTracking(view(test::sceneFrame("moon.png")), kCentre);
  EXPECT_DOUBLE_EQ(f.getDesignation().fovealPixel, 1.0);
  if (d.fovealActive) {
    const std::vector<Point2d> box = m.getTemplateOutline(TrackLevel::kFoveal);
    ASSERT_EQ(box.size(), 4U);
    EXPECT_NEAR(box[1].x - box[0].x, 32.0 * d.fovealPixel, 1.0);  // the foveal footprint
  }
}

TEST(Tracker, DisplayWithoutAWindowIsANoOpAndDrawBurnsTheOverlay) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  vpImage<unsigned char> I = toVisp(frame);
  vsrSignCorrelationTracker t;
  t.display(I);  // not initialised, no display: nothing
  t.initTracking(I, vpImagePoint(kCentre.y, kCentre.x));
  EXPECT_NO_THROW(t.display(I, vpColor::red, 2));
  vpImage<unsigned char> J(480, 640, 0);
  t.draw(J, 255);
  int lit = 0;
  for (unsigned i = 0; i < J.getHeight(); ++i) {
    for (unsigned j = 0; j < J.getWidth(); ++j) lit += J[i][j] == 255 ? 1 : 0;
  }
  // Coarse box 160x128 (576 px perimeter), foveal box, cross.
  EXPECT_GT(lit, 500);
  EXPECT_EQ(J[240][322], 255);  // the cross at the position
  EXPECT_EQ(J[5][5], 0);
  vpImage<vpRGBa> C(480, 640, vpRGBa(0, 0, 0));
  t.draw(C, vpColor::green);
  EXPECT_EQ(C[240][322].G, vpColor::green.G);
}

}  // namespace
}  // namespace vsr
