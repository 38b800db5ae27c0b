// SPDX-License-Identifier: GPL-2.0-or-later
// The tracker on real video, against a reference that does not come from any tracker.
//
// visp-images-data's "cube" sequence: 80 frames of a hand-held camera moving over a poster on a
// table, with a dotted cube standing on it; by the end the camera is about twice as close and
// has turned. The designated point (192, 144) lies on the poster, so where it is in frame k
// follows from the poster's homography H_k (frame 0 -> frame k). H_k is measured independently of
// the tracker and of frame k-1: SIFT keypoints of frame 0 matched to frame k (ratio test),
// RANSAC homography (the cube's off-plane keypoints are outliers), refined on the inliers. Its
// own quality is checked first (inliers, reprojection error), so a wrong reference fails the
// test instead of excusing the tracker.
//
// The vsr-track command-line test (cli.vsr-track.cube, a ctest fixture of this one) writes its
// track as CSV to VSR_CUBE_TRACK_CSV (defined by the build); the program's positions are checked
// the same way.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>

#include <gtest/gtest.h>

#include "vsrover/track/sign_correlation_tracker.h"
#include "vsrover_test/data.h"

namespace vsr {
namespace {

constexpr int kFrames = 80;
const cv::Point2d kDesignated{192.0, 144.0};  // column, row: on the poster, beside the cube

std::string framePath(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "cube/image.%04d.pgm", k);
  return test::dataFile(name).string();
}

struct Reference {
  std::vector<cv::Point2d> point;  // the designated point in each frame
  std::vector<int> inliers;
  std::vector<double> rmsPx;  // inlier reprojection error of each homography
};

// The designated point through the poster's homography, frame by frame (see the file comment).
const Reference& reference() {
  static const Reference ref = [] {
    Reference r;
    const cv::Ptr<cv::SIFT> sift = cv::SIFT::create(2000);
    const cv::Mat f0 = test::loadGrayMat(framePath(0));
    std::vector<cv::KeyPoint> k0;
    cv::Mat d0;
    sift->detectAndCompute(f0, cv::noArray(), k0, d0);
    cv::BFMatcher matcher(cv::NORM_L2);
    for (int k = 0; k < kFrames; ++k) {
      const cv::Mat fk = test::loadGrayMat(framePath(k));
      std::vector<cv::KeyPoint> kk;
      cv::Mat dk;
      sift->detectAndCompute(fk, cv::noArray(), kk, dk);
      std::vector<std::vector<cv::DMatch>> knn;
      matcher.knnMatch(d0, dk, knn, 2);
      std::vector<cv::Point2f> p0;
      std::vector<cv::Point2f> pk;
      for (const auto& m : knn) {
        if (m.size() == 2 && m[0].distance < 0.75F * m[1].distance) {
          p0.push_back(k0[static_cast<std::size_t>(m[0].queryIdx)].pt);
          pk.push_back(kk[static_cast<std::size_t>(m[0].trainIdx)].pt);
        }
      }
      std::vector<unsigned char> mask;
      cv::Mat H = cv::findHomography(p0, pk, cv::RANSAC, 2.0, mask, 5000, 0.999);
      std::vector<cv::Point2f> in0;
      std::vector<cv::Point2f> ink;
      for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i] != 0) {
          in0.push_back(p0[i]);
          ink.push_back(pk[i]);
        }
      }
      if (in0.size() >= 8) H = cv::findHomography(in0, ink, 0);  // least squares on the inliers
      std::vector<cv::Point2f> mapped;
      cv::perspectiveTransform(in0, mapped, H);
      double sq = 0.0;
      for (std::size_t i = 0; i < in0.size(); ++i) {
        const cv::Point2f e = mapped[i] - ink[i];
        sq += e.x * e.x + e.y * e.y;
      }
      std::vector<cv::Point2d> point{kDesignated};
      std::vector<cv::Point2d> out;
      cv::perspectiveTransform(point, out, H);
      r.point.push_back(out[0]);
      r.inliers.push_back(static_cast<int>(in0.size()));
      r.rmsPx.push_back(in0.empty() ? 1e9 : std::sqrt(sq / static_cast<double>(in0.size())));
    }
    return r;
  }();
  return ref;
}

// The reference is trustworthy: every homography rests on many poster keypoints and fits them
// to a pixel, and frame 0 maps the point onto itself.
void checkReference() {
  const Reference& r = reference();
  ASSERT_EQ(r.point.size(), static_cast<std::size_t>(kFrames));
  EXPECT_LT(std::hypot(r.point[0].x - kDesignated.x, r.point[0].y - kDesignated.y), 0.05);
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_GE(r.inliers[static_cast<std::size_t>(k)], 40) << "frame " << k;
    EXPECT_LT(r.rmsPx[static_cast<std::size_t>(k)], 1.0) << "frame " << k;
  }
  // The sequence is not trivial: the point moves far and the view zooms in.
  const cv::Point2d last = r.point.back();
  EXPECT_GT(std::hypot(last.x - kDesignated.x, last.y - kDesignated.y), 50.0);
}

struct Errors {
  double mean = 0.0;
  double max = 0.0;
  int worstFrame = 0;
};

Errors compare(const std::vector<cv::Point2d>& track) {
  const Reference& r = reference();
  Errors e;
  for (std::size_t k = 0; k < track.size(); ++k) {
    const double d = std::hypot(track[k].x - r.point[k].x, track[k].y - r.point[k].y);
    e.mean += d / static_cast<double>(track.size());
    if (d > e.max) {
      e.max = d;
      e.worstFrame = static_cast<int>(k);
    }
  }
  return e;
}

// Bounds: the point is never more than 3 px from where the poster's geometry puts it, and 1.5 px
// on average, through a 2x approach and the camera's turn.
constexpr double kMaxErrorPx = 3.0;
constexpr double kMeanErrorPx = 1.5;

std::vector<cv::Point2d> trackWithTheLibrary() {
  vsrSignCorrelationTracker tracker;
  std::vector<cv::Point2d> track;
  vpImage<unsigned char> I;
  for (int k = 0; k < kFrames; ++k) {
    const cv::Mat m = test::loadGrayMat(framePath(k));
    I.resize(static_cast<unsigned>(m.rows), static_cast<unsigned>(m.cols));
    for (int row = 0; row < m.rows; ++row) {
      for (int col = 0; col < m.cols; ++col) {
        I[static_cast<unsigned>(row)][static_cast<unsigned>(col)] = m.at<unsigned char>(row, col);
      }
    }
    if (k == 0) {
      tracker.initTracking(I, vpImagePoint(kDesignated.y, kDesignated.x));
    } else {
      const TrackResult res = tracker.trackFrame(I);
      EXPECT_TRUE(res.state == TrackState::kTracking || res.state == TrackState::kWeak)
          << "frame " << k << ": " << trackStateName(res.state);
    }
    const vpImagePoint cog = tracker.getCog();
    track.emplace_back(cog.get_j(), cog.get_i());
  }
  return track;
}

// vsr-track's CSV (frame,file,x,y,score,state) from the command-line test.
std::vector<cv::Point2d> readVsrTrackCsv() {
  std::vector<cv::Point2d> track;
  const char* csv = VSR_CUBE_TRACK_CSV;
  std::ifstream in(csv);
  EXPECT_TRUE(in) << "cannot read " << csv << " (written by the test cli.vsr-track.cube)";
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("frame,file,x,y,score,state", 0), 0U) << line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) f.push_back(cell);
    EXPECT_GE(f.size(), 6U) << line;
    if (f.size() >= 6) track.emplace_back(std::stod(f[2]), std::stod(f[3]));
  }
  return track;
}

// One test, so the reference is computed once: the reference's own quality, then the library's
// tracker and the vsr-track program against it.
TEST(RealVideoCube, TrackerAndProgramFollowThePosterPoint) {
  {
    SCOPED_TRACE("reference");
    checkReference();
  }
  const std::vector<cv::Point2d> track = trackWithTheLibrary();
  ASSERT_EQ(track.size(), static_cast<std::size_t>(kFrames));
  const Errors e = compare(track);
  RecordProperty("mean_error_px", std::to_string(e.mean));
  RecordProperty("max_error_px", std::to_string(e.max));
  std::printf("cube: mean %.2f px, max %.2f px (frame %d) from the homography reference\n", e.mean,
              e.max, e.worstFrame);
  EXPECT_LT(e.max, kMaxErrorPx) << "worst at frame " << e.worstFrame;
  EXPECT_LT(e.mean, kMeanErrorPx);

  SCOPED_TRACE("vsr-track --out CSV");
  const std::vector<cv::Point2d> program = readVsrTrackCsv();
  ASSERT_EQ(program.size(), static_cast<std::size_t>(kFrames));
  const Errors p = compare(program);
  std::printf("vsr-track: mean %.2f px, max %.2f px (frame %d)\n", p.mean, p.max, p.worstFrame);
  EXPECT_LT(p.max, kMaxErrorPx) << "worst at frame " << p.worstFrame;
  EXPECT_LT(p.mean, kMeanErrorPx);
}

}  // namespace
}  // namespace vsr
