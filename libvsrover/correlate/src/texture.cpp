// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/texture.h"

#include <cmath>
#include <cstdio>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr {
namespace {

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
    return {false, "too little texture: " + formatFixed(*report.strongFraction * 100.0, 2) +
                       "% of the patch has a DoG above the weak threshold (need " +
                       formatFixed(options.minStrongFraction * 100.0, 2) + "%)"};
  }
  if (report.signBalance < options.minSignBalance) {
    return {false, "patch is almost all one sign (balance " + formatFixed(report.signBalance, 2) +
                       ", need " + formatFixed(options.minSignBalance, 2) +
                       "): a blob or an edge, not texture"};
  }
  return {true, {}};
}

}  // namespace vsr
