// SPDX-License-Identifier: GPL-2.0-or-later
// Sequence suite of the tracker: the generated sequences' ground truth, and the tracker (default
// and paper preset) against the NCC peer on a CI-sized set of vsr-track-eval's sequences. The
// full evaluation (all peers, 120 sequences) is `vsr-track-eval` (docs/tracker.md).
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/trackeval/evaluation.h"
#include "vsrover/trackeval/sequences.h"

namespace vsr::trackeval {
namespace {

const TextureLibrary& textures() {
  static const TextureLibrary lib;
  return lib;
}

SequenceSpec specOf(const std::string& set, int index, int frames) {
  for (const SequenceSpec& s : standardSets(index + 1, frames, 1)) {
    if (s.set == set && s.name == set + (index < 10 ? "/0" : "/") + std::to_string(index)) return s;
  }
  throw std::runtime_error("no sequence " + set);
}

// Normalised cross-correlation of two equal-size patches.
double ncc(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat r;
  cv::matchTemplate(a, b, r, cv::TM_CCOEFF_NORMED);
  return r.at<float>(0, 0);
}

// The frame-k content around the truth, mapped back to frame 0's geometry (undoing the known
// scale and roll about the truth point), correlates with frame 0 around the designated point:
// the ground truth follows the content. A point 6 px off does not.
TEST(Sequences, GroundTruthFollowsTheContent) {
  for (const std::string set : {"pan_tilt", "combined"}) {
    const Sequence seq = render(specOf(set, 1, 30), textures());
    const Frame& f0 = seq.frames[0];
    cv::Mat ref;
    cv::getRectSubPix(f0.image, cv::Size(41, 41),
                      cv::Point2f(static_cast<float>(f0.truth.x), static_cast<float>(f0.truth.y)),
                      ref);
    for (std::size_t k = 5; k < seq.frames.size(); k += 6) {
      const Frame& f = seq.frames[k];
      auto backAt = [&](cv::Point2d c) {
        // Frame-0 pixel d (relative to the designated point) is at c + s R d in frame k.
        const double a = f.rollDeg * std::numbers::pi / 180.0;
        const double cs = f.scale * std::cos(a);
        const double sn = f.scale * std::sin(a);
        const cv::Matx23d M(cs, sn, c.x - cs * 20.0 - sn * 20.0, -sn, cs,
                            c.y + sn * 20.0 - cs * 20.0);
        cv::Mat back;
        cv::warpAffine(f.image, back, cv::Mat(M), cv::Size(41, 41),
                       cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
        return back;
      };
      const double at = ncc(ref, backAt(f.truth));
      const double off = ncc(ref, backAt(f.truth + cv::Point2d(6.0, 0.0)));
      EXPECT_GT(at, 0.75) << set << " frame " << k;
      EXPECT_GT(at, off + 0.1) << set << " frame " << k;
    }
    // The sequences do what their set says.
    EXPECT_NEAR(seq.frames.back().scale, seq.spec.scaleEnd / seq.spec.scaleStart, 1e-9);
  }
}

TEST(Sequences, RollJoltsStayInTheirRange) {
  const Sequence seq = render(specOf("roll_5_10", 0, 60), textures());
  double biggest = 0.0;
  for (const Frame& f : seq.frames) biggest = std::max(biggest, std::abs(f.rollDeg));
  EXPECT_GE(biggest, 5.0 - 0.5);
  EXPECT_LE(biggest, 10.0 + 0.6);  // amplitude plus sway
}

// The CI-sized evaluation: 3 sequences per set, 50 frames.
class SmallEvaluation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    e_ = new Evaluation(evaluate(standardSets(3, 50, 11),
                                 {"sign-default", "sign-paper", "opencv-ncc-128"}, textures()));
  }
  static void TearDownTestSuite() {
    delete e_;
    e_ = nullptr;
  }
  static Evaluation* e_;
};
Evaluation* SmallEvaluation::e_ = nullptr;

TEST_F(SmallEvaluation, DefaultTracksTheGoalSetsToTheEnd) {
  const Summary goal = e_->summary(0, goalSetNames());
  ASSERT_EQ(goal.sequences, 6);
  // The full evaluation measures ~95% on these sets (docs/tracker.md): 5 of these 6.
  EXPECT_GE(goal.success, 5) << markdownTable(*e_);
  const Summary all = e_->summary(0);
  EXPECT_GE(all.successRate, 0.85) << markdownTable(*e_);
  EXPECT_LT(all.meanErrorTracked, 1.0);
}

TEST_F(SmallEvaluation, DefaultBeatsThePaperPresetAndNccWithThePapersPolicy) {
  const Summary d = e_->summary(0);
  const Summary paper = e_->summary(1);
  const Summary ncc = e_->summary(2);
  EXPECT_GE(d.success, paper.success + 6) << markdownTable(*e_);
  EXPECT_GE(d.success, ncc.success + 6) << markdownTable(*e_);
}

// Pure pan/tilt is the paper tracker's design case: it keeps the target to the end, but its
// chained refreshes slide off the designated point (the paper's observation); the anchored
// default does not.
TEST_F(SmallEvaluation, PaperPresetHoldsPanTiltButSlidesOffThePoint) {
  double paperFinal = 0.0;
  double defaultFinal = 0.0;
  int n = 0;
  for (std::size_t q = 0; q < e_->sequences.size(); ++q) {
    if (e_->sequences[q].set != "pan_tilt") continue;
    const TrackRun& d = e_->runs[q][0];
    const TrackRun& p = e_->runs[q][1];
    EXPECT_TRUE(p.held.back()) << e_->sequences[q].name;
    EXPECT_LT(p.finalError, 6.0) << e_->sequences[q].name;
    paperFinal += p.finalError;
    defaultFinal += d.finalError;
    ++n;
  }
  ASSERT_EQ(n, 3);
  EXPECT_LT(defaultFinal, 0.5 * paperFinal) << "default " << defaultFinal / n << " px, paper "
                                            << paperFinal / n << " px at the last frame";
}

}  // namespace
}  // namespace vsr::trackeval
