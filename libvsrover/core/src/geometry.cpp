// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/geometry.h"

namespace vsr {

std::string toString(Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

std::string toString(const Rect& r) {
  return std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) + "x" +
         std::to_string(r.height);
}

}  // namespace vsr
