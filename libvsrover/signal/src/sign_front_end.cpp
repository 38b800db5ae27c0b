// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/sign_front_end.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "box_dog.h"
#include "vsrover/core/error.h"
#include "vsrover/signal/subsample.h"

namespace vsr {
namespace {

// Packs one row of DoG values: sign bit = (d > 0), weak bit = (|d| <= weakLimit).
void packRow(const std::int32_t* dog, int width, std::int64_t weakLimit, std::uint64_t* signs,
             std::uint64_t* weak) {
  for (int x0 = 0, k = 0; x0 < width; x0 += 64, ++k) {
    const int n = std::min(64, width - x0);
    std::uint64_t s = 0;
    std::uint64_t w = 0;
    for (int i = 0; i < n; ++i) {
      const std::int32_t d = dog[x0 + i];
      s |= static_cast<std::uint64_t>(d > 0) << i;
      w |= static_cast<std::uint64_t>(std::llabs(d) <= weakLimit) << i;
    }
    signs[k] = s;
    if (weak != nullptr) weak[k] = w;
  }
}

}  // namespace

void FrontEndOptions::validate() const {
  if (subsample && subsample->empty()) {
    throw InvalidArgument("front end: subsample size " + toString(*subsample) + " is empty");
  }
  dog.validate();
  if (!std::isfinite(weakThreshold) || weakThreshold < 0.0) {
    throw InvalidArgument("front end: weak threshold " + std::to_string(weakThreshold) +
                          " must be a finite number >= 0 (grey levels)");
  }
}

void FrontEndOptions::validateFor(Size source) const {
  if (source.empty()) throw SizeError("front end: the input image is empty");
  const Size work = subsample.value_or(source);
  if (subsample && (work.width > source.width || work.height > source.height)) {
    throw SizeError("front end: cannot subsample a " + toString(source) + " image to " +
                    toString(work) + " (larger than the image)");
  }
  if (work.width < dog.outer || work.height < dog.outer) {
    throw SizeError("front end: a " + toString(work) + " working image is smaller than the " +
                    std::to_string(dog.outer) + "x" + std::to_string(dog.outer) +
                    " outer DoG window");
  }
}

SignFrontEnd::SignFrontEnd(const FrontEndOptions& options)
    : options_(options), rows_(std::make_unique<detail::DogRows>()) {
  options_.validate();
}

SignFrontEnd::~SignFrontEnd() = default;
SignFrontEnd::SignFrontEnd(SignFrontEnd&&) noexcept = default;
SignFrontEnd& SignFrontEnd::operator=(SignFrontEnd&&) noexcept = default;

void SignFrontEnd::process(const GrayView& src, SignImage& out) {
  if (src.empty()) throw InvalidArgument("front end: the input image is empty");
  options_.validateFor(src.size());
  GrayView work = src;
  if (options_.subsample) {
    subsampleArea(src, *options_.subsample, subsampled_);
    work = view(subsampled_);
  } else {
    subsampled_ = GrayImage();
  }
  rows_->prepare(work, options_.dog);
  out.reset(work.size(), options_.weakMask,
            SignImageInfo{src.size(), options_.dog, options_.weakThreshold});
  const auto weakLimit = static_cast<std::int64_t>(
      std::floor(options_.weakThreshold * static_cast<double>(options_.dog.scale())));
  dogRow_.resize(static_cast<std::size_t>(work.width()));
  for (int y = 0; y < work.height(); ++y) {
    rows_->row(y, dogRow_.data());
    packRow(dogRow_.data(), work.width(), weakLimit, out.signRow(y),
            options_.weakMask ? out.weakRow(y) : nullptr);
  }
}

SignImage SignFrontEnd::process(const GrayView& src) {
  SignImage out;
  process(src, out);
  return out;
}

}  // namespace vsr
