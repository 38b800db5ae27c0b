// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/config/fields.h"

namespace vsr::config {

void read(const Node& n, Size& s) {
  const std::vector<int> v = fixedList<int>(n, 2, "[width, height]");
  s = Size{v[0], v[1]};
}

void write(YAML::Emitter& out, Size s) {
  out << YAML::Flow << YAML::BeginSeq << s.width << s.height << YAML::EndSeq;
}

void read(const Node& n, Point2d& p) {
  const std::vector<double> v = fixedList<double>(n, 2, "[x, y]");
  p = Point2d{v[0], v[1]};
}

void write(YAML::Emitter& out, Point2d p) {
  out << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq;
}

}  // namespace vsr::config
