// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/camera.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "check.h"

#include "vsrover/transport/topics.h"

namespace vsr::transport {

using detail::checkRange;

void CameraServerOptions::validate() const {
  if (dropEvery != 0 && (dropEvery < 2 || dropEvery > 1000)) {
    throw InvalidArgument("camera option drop_every = " + std::to_string(dropEvery) +
                          " is outside 2 .. 1000 (0: no drops)");
  }
  checkRange("camera", "delay", delay, 0.0, 5.0, " s");
  checkRange("camera", "max_queue", maxQueue, 1, 100);
  if (leftFrameId.empty() || rightFrameId.empty()) {
    throw InvalidArgument("camera option frame ids must not be empty");
  }
}

CameraServer::CameraServer(const Participant& participant, const robot::CameraModel& model,
                           const CameraServerOptions& options, std::string_view ns)
    : model_(model),
      options_((options.validate(), options)),
      leftTopic_(participant, topicName(ns, topic::kLeftImage)),
      rightTopic_(participant, topicName(ns, topic::kRightImage)),
      leftInfoTopic_(participant, topicName(ns, topic::kLeftInfo)),
      rightInfoTopic_(participant, topicName(ns, topic::kRightInfo)),
      leftWriter_(participant, leftTopic_, sensorQos()),
      rightWriter_(participant, rightTopic_, sensorQos()),
      leftInfoWriter_(participant, leftInfoTopic_, latchedQos()),
      rightInfoWriter_(participant, rightInfoTopic_, latchedQos()) {
  if (model.width < 1 || model.height < 1 || !(model.px > 0.0) || !(model.py > 0.0) ||
      !(model.baseline > 0.0)) {
    throw InvalidArgument("camera model " + std::to_string(model.width) + "x" +
                          std::to_string(model.height) + " px = " + formatNumber(model.px) +
                          " baseline = " + formatNumber(model.baseline) +
                          " is invalid (sizes, focal lengths and baseline must be positive)");
  }
  const double now = realtimeNow();
  Owned<CameraInfoMsg> left;
  fillCameraInfo(left, model, false, now, options_.leftFrameId);
  leftInfoWriter_.write(*left);
  Owned<CameraInfoMsg> right;
  fillCameraInfo(right, model, true, now, options_.rightFrameId);
  rightInfoWriter_.write(*right);
}

void CameraServer::setDrills(const CameraServerOptions& options) {
  CameraServerOptions next = options_;
  next.dropEvery = options.dropEvery;
  next.delay = options.delay;
  next.maxQueue = options.maxQueue;
  next.validate();
  options_ = next;
  while (static_cast<int>(queue_.size()) > options_.maxQueue) {
    queue_.pop_front();
    ++dropped_;
  }
}

int CameraServer::subscribers() const {
  return leftWriter_.matched().current;
}

void CameraServer::publish(const robot::StereoFrame& frame) {
  for (const GrayImage* img : {&frame.left, &frame.right}) {
    if (img->width() != model_.width || img->height() != model_.height) {
      throw SizeError("camera frame " + std::to_string(img->width()) + "x" +
                      std::to_string(img->height()) + " does not match the camera model " +
                      std::to_string(model_.width) + "x" + std::to_string(model_.height));
    }
  }
  ++handed_;
  if (options_.dropEvery > 0 && handed_ % static_cast<std::uint64_t>(options_.dropEvery) == 0) {
    ++dropped_;
    return;
  }
  if (options_.delay <= 0.0) {
    send(frame);
    return;
  }
  const auto due = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options_.delay));
  queue_.emplace_back(due, frame);
  while (static_cast<int>(queue_.size()) > options_.maxQueue) {
    queue_.pop_front();
    ++dropped_;
  }
}

double CameraServer::process() {
  while (!queue_.empty() && queue_.front().first <= Clock::now()) {
    send(queue_.front().second);
    queue_.pop_front();
  }
  if (queue_.empty()) return 1.0;
  return std::max(std::chrono::duration<double>(queue_.front().first - Clock::now()).count(), 0.0);
}

void CameraServer::send(const robot::StereoFrame& frame) {
  ImageMsg left{};
  viewImage(left, frame.left, frame.time, options_.leftFrameId.c_str());
  ImageMsg right{};
  viewImage(right, frame.right, frame.time, options_.rightFrameId.c_str());
  // Best effort: a write that fails (no buffer) loses this frame only.
  const bool ok = leftWriter_.tryWrite(left) && rightWriter_.tryWrite(right);
  if (ok) {
    ++published_;
  } else {
    ++dropped_;
  }
}

DdsStereoCamera::DdsStereoCamera(const Participant& participant,
                                 const DdsStereoCameraOptions& options)
    : leftTopic_(participant, topicName(options.ns, topic::kLeftImage)),
      rightTopic_(participant, topicName(options.ns, topic::kRightImage)),
      leftInfoTopic_(participant, topicName(options.ns, topic::kLeftInfo)),
      rightInfoTopic_(participant, topicName(options.ns, topic::kRightInfo)),
      leftReader_(participant, leftTopic_, sensorQos()),
      rightReader_(participant, rightTopic_, sensorQos()),
      leftInfoReader_(participant, leftInfoTopic_, latchedQos()),
      rightInfoReader_(participant, rightInfoTopic_, latchedQos()),
      waitset_(participant) {
  waitset_.attach(leftReader_.dataCondition());
  waitset_.attach(rightReader_.dataCondition());
}

void DdsStereoCamera::pollInfo() const {
  auto keep = [](const CameraInfoMsg& m, CameraInfoMsg& out) {
    out = CameraInfoMsg{};
    out.height = m.height;
    out.width = m.width;
    std::copy(std::begin(m.k), std::end(m.k), std::begin(out.k));
    std::copy(std::begin(m.r), std::end(m.r), std::begin(out.r));
    std::copy(std::begin(m.p), std::end(m.p), std::begin(out.p));
  };
  bool changed = false;
  leftInfoReader_.take([&](const CameraInfoMsg& m, const SampleMeta&) {
    keep(m, leftInfo_);
    haveLeftInfo_ = changed = true;
  });
  rightInfoReader_.take([&](const CameraInfoMsg& m, const SampleMeta&) {
    keep(m, rightInfo_);
    haveRightInfo_ = changed = true;
  });
  if (changed && haveLeftInfo_ && haveRightInfo_) {
    modelError_.clear();
    model_ = cameraModel(leftInfo_, rightInfo_, &modelError_);
  }
}

robot::CameraModel DdsStereoCamera::model() const {
  const std::lock_guard<std::mutex> lock(infoMutex_);
  pollInfo();
  if (!model_) {
    if (!modelError_.empty())
      throw DdsError("camera_info on " + leftInfoTopic_.name() + ": " + modelError_);
    throw DdsError("no camera_info on " + leftInfoTopic_.name() + " and " + rightInfoTopic_.name() +
                   " yet (is vsr-camera running? wait with waitForServer())");
  }
  return *model_;
}

bool DdsStereoCamera::waitForServer(double timeoutSeconds) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (true) {
    {
      const std::lock_guard<std::mutex> lock(infoMutex_);
      pollInfo();
      if (model_) return true;
    }
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void DdsStereoCamera::takeImages() {
  auto take = [&](const Reader<ImageMsg>& reader, std::deque<Half>& halves) {
    reader.take([&](const ImageMsg& m, const SampleMeta& meta) {
      Half h;
      h.stamp = toSeconds(m.header.stamp);
      h.source = meta.sourceTimestamp;
      const std::string why = copyImage(m, h.image);
      if (!why.empty()) {
        ++malformed_;
        lastError_ = reader.topicName() + ": " + why;
        return;
      }
      halves.push_back(std::move(h));
      while (halves.size() > 4) halves.pop_front();
    });
  };
  take(leftReader_, left_);
  take(rightReader_, right_);
}

bool DdsStereoCamera::pair(robot::StereoFrame& frame) {
  // The newest left image with a right partner of the same stamp, newer than the last pair.
  for (auto l = left_.rbegin(); l != left_.rend(); ++l) {
    if (l->stamp <= lastStamp_) break;
    for (auto r = right_.begin(); r != right_.end(); ++r) {
      if (r->stamp != l->stamp) continue;
      if (l->image.size() != r->image.size()) continue;
      const dds_time_t arrival = dds_time();
      timing_.transportLatency = toSeconds(arrival - std::max(l->source, r->source));
      timing_.age = toSeconds(arrival) - l->stamp;
      frame.time = l->stamp;
      frame.sequence = ++sequence_;
      frame.left = std::move(l->image);
      frame.right = std::move(r->image);
      lastStamp_ = l->stamp;
      // Drop everything up to this pair.
      const double stamp = lastStamp_;
      std::erase_if(left_, [stamp](const Half& h) { return h.stamp <= stamp; });
      std::erase_if(right_, [stamp](const Half& h) { return h.stamp <= stamp; });
      return true;
    }
  }
  return false;
}

bool DdsStereoCamera::grab(robot::StereoFrame& frame, double timeoutSeconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (true) {
    takeImages();
    if (pair(frame)) return true;
    const double left =
        std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) return false;
    waitset_.wait(left);
  }
}

}  // namespace vsr::transport
