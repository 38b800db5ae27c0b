// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/palette.h"

#include <array>

namespace vsr::report {
namespace {

// Okabe & Ito (2008), "Color Universal Design", without yellow.
constexpr std::array<Rgb, kPaletteSize> kPalette = {{
    {0, 114, 178},    // blue
    {213, 94, 0},     // vermillion
    {0, 158, 115},    // bluish green
    {204, 121, 167},  // reddish purple
    {230, 159, 0},    // orange
    {86, 180, 233},   // sky blue
    {0, 0, 0},        // black
}};

constexpr std::array<Marker, 6> kMarkers = {Marker::kCircle,  Marker::kSquare, Marker::kTriangle,
                                            Marker::kDiamond, Marker::kCross,  Marker::kPlus};

std::size_t wrap(int index, std::size_t n) {
  return static_cast<std::size_t>(index < 0 ? 0 : index) % n;
}

}  // namespace

Rgb seriesColor(int index) {
  return kPalette[wrap(index, kPalette.size())];
}

Marker seriesMarker(int index) {
  return kMarkers[wrap(index, kMarkers.size())];
}

Dash seriesDash(int index) {
  switch (wrap(index, 3 * kPalette.size()) / kPalette.size()) {
    case 0: return Dash::kSolid;
    case 1: return Dash::kDashed;
    default: return Dash::kDotted;
  }
}

std::string markerName(Marker m) {
  switch (m) {
    case Marker::kCircle: return "circle";
    case Marker::kSquare: return "square";
    case Marker::kTriangle: return "triangle";
    case Marker::kDiamond: return "diamond";
    case Marker::kCross: return "cross";
    case Marker::kPlus: return "plus";
  }
  return "unknown";
}

std::string dashName(Dash d) {
  switch (d) {
    case Dash::kSolid: return "solid";
    case Dash::kDashed: return "dashed";
    case Dash::kDotted: return "dotted";
  }
  return "unknown";
}

}  // namespace vsr::report
