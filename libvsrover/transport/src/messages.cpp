// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/messages.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::transport {

void setString(char*& field, std::string_view text) {
  char* s = static_cast<char*>(dds_alloc(text.size() + 1));
  std::memcpy(s, text.data(), text.size());
  s[text.size()] = '\0';
  if (field != nullptr) dds_free(field);
  field = s;
}

void setSequence(dds_sequence_double& field, std::span<const double> values) {
  if (field._release && field._buffer != nullptr) dds_free(field._buffer);
  field._buffer = nullptr;
  field._length = field._maximum = static_cast<uint32_t>(values.size());
  field._release = true;
  if (!values.empty()) {
    field._buffer = static_cast<double*>(dds_alloc(values.size() * sizeof(double)));
    std::memcpy(field._buffer, values.data(), values.size() * sizeof(double));
  }
}

void setSequence(dds_sequence_string& field, const std::vector<std::string>& values) {
  if (field._release && field._buffer != nullptr) {
    for (uint32_t i = 0; i < field._length; ++i) dds_free(field._buffer[i]);
    dds_free(field._buffer);
  }
  field._buffer = nullptr;
  field._length = field._maximum = static_cast<uint32_t>(values.size());
  field._release = true;
  if (!values.empty()) {
    field._buffer = static_cast<char**>(dds_alloc(values.size() * sizeof(char*)));
    for (std::size_t i = 0; i < values.size(); ++i) {
      field._buffer[i] = nullptr;
      setString(field._buffer[i], values[i]);
    }
  }
}

std::string toString(const char* field) {
  return field == nullptr ? std::string() : std::string(field);
}

std::vector<double> toVector(const dds_sequence_double& field) {
  if (field._buffer == nullptr) return {};
  return std::vector<double>(field._buffer, field._buffer + field._length);
}

TimeMsg toTimeMsg(double seconds) {
  // int32 seconds: what builtin_interfaces/Time can carry. Outside it the conversion below would
  // be undefined (a double beyond long long) or wrap; no clock of the project gets there.
  constexpr double kFirst = -2147483648.0;
  constexpr double kEnd = 2147483648.0;
  if (!(seconds >= kFirst && seconds < kEnd - 1.0)) {
    throw InvalidArgument("time " + formatNumber(seconds) +
                          " s cannot be a builtin_interfaces/Time (int32 seconds)");
  }
  TimeMsg t{};
  const double whole = std::floor(seconds);
  auto nanos = static_cast<long long>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<long long>(whole);
  if (nanos >= 1000000000LL) {
    nanos -= 1000000000LL;
    ++sec;
  }
  t.sec = static_cast<int32_t>(sec);
  t.nanosec = static_cast<uint32_t>(nanos);
  return t;
}

double toSeconds(const TimeMsg& time) {
  return static_cast<double>(time.sec) + static_cast<double>(time.nanosec) * 1e-9;
}

double realtimeNow() {
  return toSeconds(dds_time());
}

double toSeconds(dds_time_t time) {
  return static_cast<double>(time) * 1e-9;
}

void viewImage(ImageMsg& msg, const GrayImage& image, double stamp, const char* frameId) {
  msg.header.stamp = toTimeMsg(stamp);
  msg.header.frame_id = const_cast<char*>(frameId);
  msg.height = static_cast<uint32_t>(image.height());
  msg.width = static_cast<uint32_t>(image.width());
  msg.encoding = const_cast<char*>("mono8");
  msg.is_bigendian = 0;
  msg.step = static_cast<uint32_t>(image.width());
  const auto n = static_cast<uint32_t>(static_cast<std::size_t>(image.width()) *
                                       static_cast<std::size_t>(image.height()));
  msg.data._length = msg.data._maximum = n;
  msg.data._buffer = const_cast<uint8_t*>(image.data());
  msg.data._release = false;
}

std::string copyImage(const ImageMsg& msg, GrayImage& out) {
  const std::string encoding = toString(msg.encoding);
  if (encoding != "mono8" && encoding != "8UC1") {
    return "encoding '" + encoding + "' is not mono8";
  }
  const std::uint64_t need = static_cast<std::uint64_t>(msg.step) * msg.height;
  if (msg.width == 0 || msg.height == 0 || msg.width > 65536 || msg.height > 65536 ||
      msg.step < msg.width || msg.data._length < need || msg.data._buffer == nullptr) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%ux%u image with step %u does not fit its %u data bytes",
                  msg.width, msg.height, msg.step, msg.data._length);
    return buf;
  }
  const int w = static_cast<int>(msg.width);
  const int h = static_cast<int>(msg.height);
  out.reshape(w, h);
  for (int y = 0; y < h; ++y) {
    std::memcpy(out.row(y), msg.data._buffer + static_cast<std::size_t>(y) * msg.step,
                static_cast<std::size_t>(w));
  }
  return {};
}

void fillCameraInfo(Owned<CameraInfoMsg>& msg, const robot::CameraModel& model, bool right,
                    double stamp, std::string_view frameId) {
  CameraInfoMsg& m = *msg;
  m.header.stamp = toTimeMsg(stamp);
  setString(m.header.frame_id, frameId);
  m.height = static_cast<uint32_t>(model.height);
  m.width = static_cast<uint32_t>(model.width);
  setString(m.distortion_model, "plumb_bob");
  const double zeros[5] = {0, 0, 0, 0, 0};
  setSequence(m.d, zeros);
  const double k[9] = {model.px, 0, model.u0, 0, model.py, model.v0, 0, 0, 1};
  const double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double tx = right ? -model.px * model.baseline : 0.0;
  const double p[12] = {model.px, 0, model.u0, tx, 0, model.py, model.v0, 0, 0, 0, 1, 0};
  std::memcpy(m.k, k, sizeof k);
  std::memcpy(m.r, r, sizeof r);
  std::memcpy(m.p, p, sizeof p);
  m.binning_x = m.binning_y = 0;
  m.roi = sensor_msgs_msg_dds__RegionOfInterest_{};
}

std::optional<robot::CameraModel> cameraModel(const CameraInfoMsg& left, const CameraInfoMsg& right,
                                              std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<robot::CameraModel> {
    if (error != nullptr) *error = why;
    return std::nullopt;
  };
  if (left.width != right.width || left.height != right.height) {
    return fail("left and right camera_info sizes differ (" + std::to_string(left.width) + "x" +
                std::to_string(left.height) + " vs " + std::to_string(right.width) + "x" +
                std::to_string(right.height) + ")");
  }
  if (left.width == 0 || left.height == 0) return fail("camera_info has size 0");
  for (int i : {0, 2, 4, 5}) {
    if (std::abs(left.k[i] - right.k[i]) > 1e-9 * (1.0 + std::abs(left.k[i]))) {
      return fail("left and right camera_info intrinsics differ (K[" + std::to_string(i) + "])");
    }
  }
  robot::CameraModel m;
  m.width = static_cast<int>(left.width);
  m.height = static_cast<int>(left.height);
  m.px = left.k[0];
  m.py = left.k[4];
  m.u0 = left.k[2];
  m.v0 = left.k[5];
  if (!(m.px > 0.0) || !(m.py > 0.0)) return fail("camera_info focal length is not positive");
  const double fx = right.p[0] != 0.0 ? right.p[0] : m.px;
  m.baseline = -right.p[3] / fx;
  if (!(m.baseline > 0.0)) {
    return fail("right camera_info P[3] = " + std::to_string(right.p[3]) +
                " gives no positive baseline (expected -fx * baseline)");
  }
  return m;
}

}  // namespace vsr::transport
