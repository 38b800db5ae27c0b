// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/texture.h"

#include <cmath>
#include <cstdio>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

void checkFraction(const char* name, double v) {
  if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
    throw InvalidArgument(std::string("texture option ") + name + " = " + std::to_string(v) +
                          " is outside [0, 1]");
  }
}

}  // namespace

void TextureOptions::validate() const {
  checkFraction("minStrongFraction", minStrongFraction);
  checkFraction("minSignBalance", minSignBalance);
}

TextureVerdict assessTexture(const TextureReport& report, const TextureOptions& options) {
  options.validate();
  if (report.strongFraction && *report.strongFraction < options.minStrongFraction) {
    return {false, "too little texture: " + fixed(*report.strongFraction * 100.0) +
                       "% of the patch has a DoG above the weak threshold (need " +
                       fixed(options.minStrongFraction * 100.0) + "%)"};
  }
  if (report.signBalance < options.minSignBalance) {
    return {false, "patch is almost all one sign (balance " + fixed(report.signBalance) +
                       ", need " + fixed(options.minSignBalance) + "): a blob or an edge, not texture"};
  }
  return {true, {}};
}

}  // namespace vsr
