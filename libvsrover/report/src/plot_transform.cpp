// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/plot_transform.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "vsrover/core/error.h"

namespace vsr::report {

PlotTransform::PlotTransform(Rect area, double xMin, double xMax, double yMin, double yMax,
                             bool logY)
    : area_(area), xMin_(xMin), xMax_(xMax), yMin_(yMin), yMax_(yMax), logY_(logY) {
  std::ostringstream why;
  if (area.width < 2 || area.height < 2) why << "area " << toString(area) << " is smaller than 2x2";
  if (!std::isfinite(xMin) || !std::isfinite(xMax) || !(xMin < xMax)) {
    why << "x range [" << xMin << ", " << xMax << "] must be finite and increasing";
  }
  if (!std::isfinite(yMin) || !std::isfinite(yMax) || !(yMin < yMax)) {
    why << "y range [" << yMin << ", " << yMax << "] must be finite and increasing";
  }
  if (logY && !(yMin > 0.0)) why << "log y axis needs yMin > 0, got " << yMin;
  if (!why.str().empty()) throw InvalidArgument("PlotTransform: " + why.str());
}

double PlotTransform::column(double x) const {
  return area_.x + (x - xMin_) / (xMax_ - xMin_) * (area_.width - 1);
}

double PlotTransform::yScaled(double y) const {
  return logY_ ? std::log10(y) : y;
}

double PlotTransform::row(double y) const {
  if (logY_ && !(y > 0.0)) return std::numeric_limits<double>::infinity();
  const double lo = yScaled(yMin_);
  const double hi = yScaled(yMax_);
  return area_.y + (area_.height - 1) - (yScaled(y) - lo) / (hi - lo) * (area_.height - 1);
}

Point2d PlotTransform::toData(Point2d pixel) const {
  const double x = xMin_ + (pixel.x - area_.x) / (area_.width - 1) * (xMax_ - xMin_);
  const double lo = yScaled(yMin_);
  const double hi = yScaled(yMax_);
  const double s = lo + (area_.y + (area_.height - 1) - pixel.y) / (area_.height - 1) * (hi - lo);
  return Point2d{x, logY_ ? std::pow(10.0, s) : s};
}

bool PlotTransform::inside(double x, double y) const {
  return x >= xMin_ && x <= xMax_ && y >= yMin_ && y <= yMax_;
}

}  // namespace vsr::report
