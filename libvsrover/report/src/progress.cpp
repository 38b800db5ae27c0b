// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::report {
namespace {

using std::chrono::duration;
using Seconds = duration<double>;

constexpr std::uint64_t kMaxStride = 1U << 16;
constexpr Seconds kGrowBelow{0.005};    // checks closer than this: read the clock less often
constexpr Seconds kShrinkAbove{0.020};  // further apart: retarget to kTarget
constexpr Seconds kTarget{0.010};

std::string seconds(double s) {
  char buf[32];
  if (s < 60.0) {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  } else if (s < 3600.0) {
    const long t = std::lround(s);
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  } else {
    const long m = std::lround(s / 60.0);
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", m / 60, m % 60);
  }
  return buf;
}

std::string rate(double r) {
  char buf[32];
  if (r >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.2fM/s", r / 1e6);
  } else if (r >= 1e4) {
    std::snprintf(buf, sizeof buf, "%.1fk/s", r / 1e3);
  } else if (r >= 100.0) {
    std::snprintf(buf, sizeof buf, "%.0f/s", r);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g/s", r);
  }
  return buf;
}

}  // namespace

void ProgressOptions::validate() const {
  if (!(redrawSeconds >= 0.001 && redrawSeconds <= 60.0)) {
    throw InvalidArgument("ProgressOptions::redrawSeconds " + formatNumber(redrawSeconds) +
                          " is outside 0.001 .. 60");
  }
  if (plainPercentStep < 1 || plainPercentStep > 50) {
    throw InvalidArgument("ProgressOptions::plainPercentStep " + std::to_string(plainPercentStep) +
                          " is outside 1 .. 50");
  }
  if (!(plainSeconds > 0.0) || !std::isfinite(plainSeconds)) {
    throw InvalidArgument("ProgressOptions::plainSeconds " + formatNumber(plainSeconds) +
                          " must be finite and > 0");
  }
  if (barWidth < 0 || barWidth > 200) {
    throw InvalidArgument("ProgressOptions::barWidth " + std::to_string(barWidth) +
                          " is outside 0 .. 200");
  }
}

Progress::Progress(std::string label, std::uint64_t total, ProgressOptions options)
    : label_(std::move(label)), total_(total), options_(std::move(options)) {
  options_.validate();
  out_ = options_.out != nullptr ? options_.out : &std::cerr;
  mode_ = options_.mode;
  if (mode_ == ProgressOptions::Mode::kAuto) {
    const bool toStderr = options_.out == nullptr || options_.out == &std::cerr;
    mode_ = toStderr && ::isatty(STDERR_FILENO) == 1 ? ProgressOptions::Mode::kTty
                                                     : ProgressOptions::Mode::kPlain;
  }
  if (options_.quiet) {
    nextCheck_ = kNever;
    return;
  }
  start_ = now();
  lastCheck_ = start_;
  lastDraw_ = start_;
  const bool byBuckets = mode_ == ProgressOptions::Mode::kPlain && total_ > 0;
  nextCheck_ = byBuckets ? threshold(1) : 0;
}

Progress::~Progress() {
  try {
    finish();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw
  }
}

Progress::Clock::time_point Progress::now() {
  ++clockReads_;
  return options_.clock ? options_.clock() : Clock::now();
}

std::uint64_t Progress::threshold(int bucket) const {
  // ceil(total * percent / 100) without overflow.
  const auto p =
      static_cast<std::uint64_t>(bucket) * static_cast<std::uint64_t>(options_.plainPercentStep);
  return total_ / 100 * p + (total_ % 100 * p + 99) / 100;
}

void Progress::check() {
  if (finished_) {
    nextCheck_ = kNever;
    return;
  }
  const Clock::time_point t = now();
  if (mode_ == ProgressOptions::Mode::kPlain && total_ > 0) {
    const int last = 100 / options_.plainPercentStep;
    int b = bucket_;
    while (b < last && threshold(b + 1) <= done_) ++b;
    if (b > bucket_) {
      bucket_ = b;
      printPlain(t);
    }
    started_ = true;
    nextCheck_ = bucket_ < last ? threshold(bucket_ + 1) : kNever;
    return;
  }
  // Time-driven modes: adapt how many updates pass between clock reads.
  if (started_) {
    const Seconds dt = t - lastCheck_;
    if (dt < kGrowBelow) {
      stride_ = std::min(stride_ * 2, kMaxStride);
    } else if (dt > kShrinkAbove) {
      stride_ = std::max<std::uint64_t>(
          1, static_cast<std::uint64_t>(static_cast<double>(stride_) * (kTarget / dt)));
    }
  }
  lastCheck_ = t;
  if (mode_ == ProgressOptions::Mode::kTty) {
    if (!started_ || Seconds(t - lastDraw_).count() >= options_.redrawSeconds) {
      drawTty(t, false);
      lastDraw_ = t;
    }
  } else if (Seconds(t - lastDraw_).count() >= options_.plainSeconds) {
    printPlain(t);
    lastDraw_ = t;
  }
  started_ = true;
  nextCheck_ = done_ > kNever - stride_ ? kNever : done_ + stride_;
}

std::string Progress::status(Clock::time_point t) const {
  const double elapsed = Seconds(t - start_).count();
  const double r = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  char buf[96];
  std::string s;
  if (total_ > 0) {
    std::snprintf(buf, sizeof buf, "%3.0f%% (%llu/%llu)",
                  std::floor(100.0 * static_cast<double>(done_) / static_cast<double>(total_)),
                  static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_));
    s = buf;
    if (r > 0.0) {
      s += ", " + rate(r);
      if (done_ < total_) s += ", ETA " + seconds(static_cast<double>(total_ - done_) / r);
    }
  } else {
    s = std::to_string(done_) + " done";
    if (r > 0.0) s += ", " + rate(r);
    s += ", " + seconds(elapsed);
  }
  return s;
}

void Progress::drawTty(Clock::time_point t, bool final) {
  std::string line = label_ + " ";
  if (final) {
    const double elapsed = Seconds(t - start_).count();
    line = label_ + ": done " + std::to_string(done_) + " in " + seconds(elapsed);
    if (elapsed > 0.0) line += " (" + rate(static_cast<double>(done_) / elapsed) + ")";
  } else {
    if (total_ > 0 && options_.barWidth > 0) {
      const double f = std::min(1.0, static_cast<double>(done_) / static_cast<double>(total_));
      const auto filled = static_cast<std::size_t>(f * options_.barWidth);
      line += "[" + std::string(filled, '#') +
              std::string(static_cast<std::size_t>(options_.barWidth) - filled, '.') + "] ";
    }
    line += status(t);
  }
  const std::size_t width = line.size();
  if (width < lastWidth_) line += std::string(lastWidth_ - width, ' ');  // erase the old tail
  lastWidth_ = width;
  *out_ << '\r' << line;
  if (final) *out_ << '\n';
  out_->flush();
}

void Progress::printPlain(Clock::time_point t) {
  *out_ << label_ << ": " << status(t) << '\n';
  out_->flush();
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  nextCheck_ = kNever;
  if (options_.quiet) return;
  const Clock::time_point t = now();
  if (mode_ == ProgressOptions::Mode::kTty) {
    drawTty(t, true);
    return;
  }
  const double elapsed = Seconds(t - start_).count();
  *out_ << label_ << ": done " << done_ << " in " << seconds(elapsed);
  if (elapsed > 0.0) *out_ << " (" << rate(static_cast<double>(done_) / elapsed) << ")";
  *out_ << '\n';
  out_->flush();
}

}  // namespace vsr::report
