// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/trackeval/peers.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/tt/vpTemplateTrackerWarpSRT.h>
#include <visp3/tt/vpTemplateTrackerZNCCInverseCompositional.h>
#include <visp3/tt/vpTemplateTrackerZone.h>

#include "vsrover/core/error.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/track/sign_correlation_tracker.h"
#include "vsrover/track/tracker_yaml.h"

namespace vsr::trackeval {
namespace {

// Side of the box handed to the box trackers (CSRT, KCF, ViSP): about the feature's size when
// it is designated (80-90 pixels across at the start of an approach).
constexpr int kBox = 80;

class SignTracker final : public PeerTracker {
 public:
  SignTracker(std::string id, std::string label, const TrackerOptions& o)
      : id_(std::move(id)), label_(std::move(label)), tracker_(o) {}
  [[nodiscard]] std::string id() const override { return id_; }
  [[nodiscard]] std::string label() const override { return label_; }
  bool init(const cv::Mat& frame, cv::Point2d point) override {
    try {
      tracker_.initTracking(view(frame), Point2d{point.x, point.y});
    } catch (const vsr::Exception&) {
      return false;
    }
    return true;
  }
  bool update(const cv::Mat& frame, cv::Point2d& point) override {
    const TrackResult r = tracker_.trackFrame(view(frame));
    point = cv::Point2d(r.position.x, r.position.y);
    return r.state == TrackState::kTracking || r.state == TrackState::kWeak;
  }

 private:
  std::string id_;
  std::string label_;
  vsrSignCorrelationTracker tracker_;
};

// Vertex offset of a parabola through three samples (0 when not a maximum).
double parabola(double l, double c, double r) {
  const double d = l - 2.0 * c + r;
  return d < 0.0 ? std::clamp(0.5 * (l - r) / d, -0.5, 0.5) : 0.0;
}

// matchTemplate NCC with the paper's policies: template refreshed every 5 cycles at the tracked
// (sub-pixel) position, loss after 3 below-threshold peaks. `size` is the working image size
// (128x120 like the paper, or the full resolution); `window` the search half-size around the
// last position in working pixels (0: the whole image, the paper's).
class NccTracker final : public PeerTracker {
 public:
  NccTracker(std::string id, std::string label, std::optional<cv::Size> work, int templ, int window)
      : id_(std::move(id)), label_(std::move(label)), work_(work), templ_(templ), window_(window) {}
  [[nodiscard]] std::string id() const override { return id_; }
  [[nodiscard]] std::string label() const override { return label_; }

  bool init(const cv::Mat& frame, cv::Point2d point) override {
    prepare(frame);
    sx_ = static_cast<double>(frame.cols) / image_.cols;
    sy_ = static_cast<double>(frame.rows) / image_.rows;
    q_ = toWork(point);
    cut();
    misses_ = 0;
    cycles_ = 0;
    return true;
  }

  bool update(const cv::Mat& frame, cv::Point2d& point) override {
    prepare(frame);
    cv::Rect area(0, 0, image_.cols, image_.rows);
    if (window_ > 0) {
      const int h = templ_ / 2;
      area = cv::Rect(static_cast<int>(std::lround(q_.x)) - window_ - h,
                      static_cast<int>(std::lround(q_.y)) - window_ - h, 2 * window_ + templ_,
                      2 * window_ + templ_) &
             area;
    }
    bool found = false;
    if (area.width >= templ_ + 2 && area.height >= templ_ + 2) {
      cv::matchTemplate(image_(area), templ_img_, result_, cv::TM_CCOEFF_NORMED);
      double best = 0.0;
      cv::Point loc;
      cv::minMaxLoc(result_, nullptr, &best, nullptr, &loc);
      if (best >= kMinScore) {
        double dx = 0.0;
        double dy = 0.0;
        if (loc.x > 0 && loc.x + 1 < result_.cols) {
          dx = parabola(result_.at<float>(loc.y, loc.x - 1), result_.at<float>(loc.y, loc.x),
                        result_.at<float>(loc.y, loc.x + 1));
        }
        if (loc.y > 0 && loc.y + 1 < result_.rows) {
          dy = parabola(result_.at<float>(loc.y - 1, loc.x), result_.at<float>(loc.y, loc.x),
                        result_.at<float>(loc.y + 1, loc.x));
        }
        const double c = (templ_ - 1) / 2.0;
        q_ = cv::Point2d(area.x + loc.x + dx + c, area.y + loc.y + dy + c);
        found = true;
      }
    }
    ++cycles_;
    if (found) {
      misses_ = 0;
      if (cycles_ % kRefreshEvery == 0) cut();
    } else {
      ++misses_;
    }
    point = toSource(q_);
    return misses_ < kLossCount;
  }

 private:
  static constexpr double kMinScore = 0.6;
  static constexpr int kRefreshEvery = 5;
  static constexpr int kLossCount = 3;

  void prepare(const cv::Mat& frame) {
    if (work_) {
      cv::resize(frame, image_, *work_, 0, 0, cv::INTER_AREA);
    } else {
      image_ = frame;
    }
  }
  void cut() {
    cv::getRectSubPix(image_, cv::Size(templ_, templ_),
                      cv::Point2f(static_cast<float>(q_.x), static_cast<float>(q_.y)), templ_img_);
  }
  [[nodiscard]] cv::Point2d toWork(cv::Point2d p) const {
    return {(p.x + 0.5) / sx_ - 0.5, (p.y + 0.5) / sy_ - 0.5};
  }
  [[nodiscard]] cv::Point2d toSource(cv::Point2d q) const {
    return {(q.x + 0.5) * sx_ - 0.5, (q.y + 0.5) * sy_ - 0.5};
  }

  std::string id_;
  std::string label_;
  std::optional<cv::Size> work_;
  int templ_;
  int window_;
  cv::Mat image_;
  cv::Mat templ_img_;
  cv::Mat result_;
  cv::Point2d q_;
  double sx_ = 1.0;
  double sy_ = 1.0;
  int misses_ = 0;
  long cycles_ = 0;
};

// OpenCV's CSRT or KCF on a kBox x kBox box centred on the point.
class OpenCvTracker final : public PeerTracker {
 public:
  explicit OpenCvTracker(bool csrt) : csrt_(csrt) {}
  [[nodiscard]] std::string id() const override { return csrt_ ? "opencv-csrt" : "opencv-kcf"; }
  [[nodiscard]] std::string label() const override { return csrt_ ? "OpenCV CSRT" : "OpenCV KCF"; }
  bool init(const cv::Mat& frame, cv::Point2d point) override {
    if (csrt_) {
      tracker_ = cv::TrackerCSRT::create();
    } else {
      tracker_ = cv::TrackerKCF::create();
    }
    // Their default features (HOG and colour names) want a colour image: the grey frame is given
    // as BGR, as a user of a monochrome camera would.
    cv::cvtColor(frame, bgr_, cv::COLOR_GRAY2BGR);
    box_ = cv::Rect(static_cast<int>(std::lround(point.x)) - kBox / 2,
                    static_cast<int>(std::lround(point.y)) - kBox / 2, kBox, kBox);
    offset_ = cv::Point2d(point.x - (box_.x + kBox / 2.0), point.y - (box_.y + kBox / 2.0));
    tracker_->init(bgr_, box_);
    return true;
  }
  bool update(const cv::Mat& frame, cv::Point2d& point) override {
    cv::cvtColor(frame, bgr_, cv::COLOR_GRAY2BGR);
    cv::Rect box;
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = tracker_->update(bgr_, box);
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (ok) box_ = box;
    // The point keeps its place in the box (scaled with it).
    const double k = box_.width / static_cast<double>(kBox);
    point = cv::Point2d(box_.x + box_.width / 2.0 + k * offset_.x,
                        box_.y + box_.height / 2.0 + k * offset_.y);
    return ok;
  }
  [[nodiscard]] double lastTrackerSeconds() const override { return seconds_; }

 private:
  bool csrt_;
  cv::Mat bgr_;
  double seconds_ = 0.0;
  cv::Ptr<cv::Tracker> tracker_;
  cv::Rect box_;
  cv::Point2d offset_;
};

// ViSP's template tracker: ZNCC, inverse compositional, scale-rotation-translation warp,
// 3-level pyramid, on a kBox x kBox zone.
class VispTemplateTracker final : public PeerTracker {
 public:
  [[nodiscard]] std::string id() const override { return "visp-tt-zncc"; }
  [[nodiscard]] std::string label() const override { return "ViSP vpTemplateTracker ZNCC (SRT)"; }
  bool init(const cv::Mat& frame, cv::Point2d point) override {
    toVisp(frame);
    warp_ = std::make_unique<vpTemplateTrackerWarpSRT>();
    tracker_ = std::make_unique<vpTemplateTrackerZNCCInverseCompositional>(warp_.get());
    tracker_->setSampling(2, 2);
    tracker_->setLambda(0.001);
    tracker_->setIterationMax(50);
    tracker_->setPyramidal(3, 1);
    const double h = kBox / 2.0;
    const vpImagePoint tl(point.y - h, point.x - h);
    const vpImagePoint tr(point.y - h, point.x + h);
    const vpImagePoint br(point.y + h, point.x + h);
    const vpImagePoint bl(point.y + h, point.x - h);
    vpTemplateTrackerZone zone;
    zone.add(vpTemplateTrackerTriangle(tl, tr, br));
    zone.add(vpTemplateTrackerTriangle(tl, br, bl));
    try {
      tracker_->initFromZone(I_, zone);
    } catch (const std::exception&) {
      return false;
    }
    ref_.resize(2);
    ref_[0] = point.x;
    ref_[1] = point.y;
    lost_ = false;
    return true;
  }
  bool update(const cv::Mat& frame, cv::Point2d& point) override {
    toVisp(frame);
    const auto t0 = std::chrono::steady_clock::now();
    if (!lost_) {
      try {
        tracker_->track(I_);
      } catch (const std::exception&) {
        lost_ = true;
      }
    }
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    vpColVector cur(2);
    warp_->warpX(ref_, cur, tracker_->getp());
    point = cv::Point2d(cur[0], cur[1]);
    if (!std::isfinite(point.x) || !std::isfinite(point.y)) lost_ = true;
    return !lost_;
  }
  [[nodiscard]] double lastTrackerSeconds() const override { return seconds_; }

 private:
  double seconds_ = 0.0;
  void toVisp(const cv::Mat& frame) {
    I_.resize(static_cast<unsigned>(frame.rows), static_cast<unsigned>(frame.cols));
    for (int y = 0; y < frame.rows; ++y) {
      std::copy(frame.ptr<std::uint8_t>(y), frame.ptr<std::uint8_t>(y) + frame.cols,
                I_[static_cast<unsigned>(y)]);
    }
  }
  vpImage<unsigned char> I_;
  std::unique_ptr<vpTemplateTrackerWarpSRT> warp_;
  std::unique_ptr<vpTemplateTrackerZNCCInverseCompositional> tracker_;
  vpColVector ref_;
  bool lost_ = false;
};

}  // namespace

std::vector<std::string> trackerIds() {
  return {"sign-paper",  "sign-default", "opencv-ncc-128", "opencv-ncc-full",
          "opencv-csrt", "opencv-kcf",   "visp-tt-zncc"};
}

std::unique_ptr<PeerTracker> makeTracker(const std::string& id) {
  if (id == "sign-paper") {
    return std::make_unique<SignTracker>(id, "sign correlation, paper preset",
                                         TrackerOptions::paper());
  }
  if (id == "sign-default") {
    return std::make_unique<SignTracker>(id, "sign correlation, default", TrackerOptions{});
  }
  if (id == "opencv-ncc-128") {
    return std::make_unique<NccTracker>(id, "OpenCV NCC 128x120, paper refresh", cv::Size(128, 120),
                                        32, 0);
  }
  if (id == "opencv-ncc-full") {
    return std::make_unique<NccTracker>(id, "OpenCV NCC full-res window, paper refresh",
                                        std::nullopt, 64, 40);
  }
  if (id.rfind("sign-yaml:", 0) == 0) {
    // Any configuration of this library's tracker, from a YAML file (for ablations).
    const std::string file = id.substr(10);
    return std::make_unique<SignTracker>(id, "sign correlation, " + file,
                                         config::loadTrackerOptions(file));
  }
  if (id == "opencv-csrt") return std::make_unique<OpenCvTracker>(true);
  if (id == "opencv-kcf") return std::make_unique<OpenCvTracker>(false);
  if (id == "visp-tt-zncc") return std::make_unique<VispTemplateTracker>();
  std::string known;
  for (const auto& k : trackerIds()) known += (known.empty() ? "" : ", ") + k;
  throw InvalidArgument("unknown tracker '" + id + "' (known: " + known + ")");
}

}  // namespace vsr::trackeval
