// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/dog.h"

#include <algorithm>
#include <string>

#include "box_dog.h"

#include "vsrover/core/error.h"

namespace vsr {

void DogOptions::validate() const {
  if (inner < 1 || inner > kMaxWindow) {
    throw InvalidArgument("DoG inner window " + std::to_string(inner) + " is outside 1.." +
                          std::to_string(kMaxWindow));
  }
  if (outer <= inner || outer > kMaxWindow) {
    throw InvalidArgument("DoG outer window " + std::to_string(outer) +
                          " must be larger than the inner window " + std::to_string(inner) +
                          " and at most " + std::to_string(kMaxWindow));
  }
}

std::int64_t DogOptions::scale() const {
  return static_cast<std::int64_t>(inner) * inner * outer * outer;
}

void computeDog(const GrayView& src, const DogOptions& options, Image<std::int32_t>& dog) {
  if (src.empty()) throw InvalidArgument("computeDog: the input image is empty");
  options.validate();
  detail::DogRows rows;
  rows.prepare(src, options);
  dog.resize(src.width(), src.height());
  for (int y = 0; y < src.height(); ++y) {
    std::copy(rows.row(y), rows.row(y) + src.width(), dog.row(y));
  }
}

}  // namespace vsr
