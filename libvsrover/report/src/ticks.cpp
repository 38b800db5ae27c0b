// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::report {
namespace {

constexpr double kEps = 1e-9;
constexpr long kMaxTicks = 1000;

void checkBounds(const char* what, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
    throw InvalidArgument(std::string(what) + ": the range [" + formatNumber(lo, 17) + ", " +
                          formatNumber(hi, 17) + "] must be finite with lo <= hi");
  }
}

// Decimals needed to write multiples of step exactly (0 .. 15).
int decimalsFor(double step) {
  for (int d = 0; d < 15; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return 15;
}

}  // namespace

double niceStep(double span, int targetCount) {
  if (!std::isfinite(span) || span <= 0.0) {
    throw InvalidArgument("niceStep: span " + formatNumber(span, 17) + " must be finite and > 0");
  }
  if (targetCount < 1) {
    throw InvalidArgument("niceStep: targetCount " + std::to_string(targetCount) + " must be >= 1");
  }
  const double raw = span / targetCount;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw * (1.0 - kEps)) return m * magnitude;
  }
  return 10.0 * magnitude;
}

Ticks niceTicks(double lo, double hi, int targetCount, bool expand) {
  checkBounds("niceTicks", lo, hi);
  if (targetCount < 1) {
    throw InvalidArgument("niceTicks: targetCount " + std::to_string(targetCount) +
                          " must be >= 1");
  }
  if (hi == lo) {
    const double d = lo != 0.0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= d;
    hi += d;
  }
  Ticks t;
  t.step = niceStep(hi - lo, targetCount);
  double k0 = 0.0;
  double k1 = 0.0;
  if (expand) {
    k0 = std::floor(lo / t.step + kEps);
    k1 = std::ceil(hi / t.step - kEps);
    t.lo = k0 * t.step;
    t.hi = k1 * t.step;
  } else {
    k0 = std::ceil(lo / t.step - kEps);
    k1 = std::floor(hi / t.step + kEps);
    t.lo = lo;
    t.hi = hi;
  }
  if (!(t.hi > t.lo)) {
    throw InvalidArgument("niceTicks: range [" + formatNumber(lo, 17) + ", " +
                          formatNumber(hi, 17) + "] is too narrow for its magnitude");
  }
  if (k1 - k0 > kMaxTicks) k1 = k0 + kMaxTicks;  // rounding trouble at extreme magnitudes
  const auto count = static_cast<long>(k1 - k0);
  for (long i = 0; i <= count; ++i) {
    const double v = std::clamp((k0 + static_cast<double>(i)) * t.step, t.lo, t.hi);
    t.values.push_back(v);
    t.labels.push_back(formatTick(v, t.step));
  }
  return t;
}

Ticks logTicks(double lo, double hi, bool expand) {
  checkBounds("logTicks", lo, hi);
  if (lo <= 0.0) {
    throw InvalidArgument("logTicks: lower bound " + formatNumber(lo, 17) +
                          " must be > 0 on a log axis");
  }
  int d0 = static_cast<int>(std::floor(std::log10(lo) + kEps));
  int d1 = static_cast<int>(std::ceil(std::log10(hi) - kEps));
  if (d1 <= d0) d1 = d0 + 1;
  Ticks t;
  t.step = 0.0;
  t.lo = expand ? std::pow(10.0, d0) : lo;
  t.hi = expand ? std::pow(10.0, d1) : hi;
  if (t.hi <= t.lo) t.hi = t.lo * 10.0;
  const int decades = d1 - d0;
  const int every = decades < 3 ? 1 : (decades + 7) / 8;
  const double tolLo = t.lo * (1.0 - kEps);
  const double tolHi = t.hi * (1.0 + kEps);
  for (int k = d0; k <= d1; ++k) {
    if (decades >= 3 && k % every != 0) continue;
    const double decade = std::pow(10.0, k);
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && decades >= 3) continue;
      const double v = m * decade;
      if (v < tolLo || v > tolHi) continue;
      t.values.push_back(std::clamp(v, t.lo, t.hi));
      t.labels.push_back(formatTick(v, 0.0));
    }
  }
  return t;
}

std::string formatTick(double value, double step) {
  char buf[64];
  if (step > 0.0 && std::abs(value) < step * 1e-6) value = 0.0;
  if (value == 0.0) return "0";
  const double mag = std::abs(value);
  if (step <= 0.0) {
    std::snprintf(buf, sizeof buf, "%g", value);
  } else if (mag >= 1e6 || step < 1e-4) {
    const int digits =
        static_cast<int>(std::floor(std::log10(mag)) - std::floor(std::log10(step))) + 1;
    std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 15), value);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", decimalsFor(step), value);
  }
  return buf;
}

}  // namespace vsr::report
