// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/sign_front_end.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <climits>

#include "box_dog.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/multiversion.h"
#include "vsrover/signal/subsample.h"

namespace vsr {
namespace {

// Packs eight 0/1 bytes (least significant byte first) into eight bits, LSB first: the multiply
// moves byte i's low bit to bit 56 + i without carries between them.
inline std::uint64_t packBytes(const std::uint8_t* flags) {
  std::uint64_t v;
  std::memcpy(&v, flags, sizeof v);
  return (v * 0x0102040810204080ULL) >> 56;
}

// Per-pixel flags of one row: sign = (d > 0), weak = (|d| <= weakLimit), padded with zeros.
VSR_MULTIVERSION void flagRow(const std::int32_t* dog, int width, int padded,
                              std::int32_t weakLimit, std::uint8_t* signFlags,
                              std::uint8_t* weakFlags) {
  for (int x = 0; x < width; ++x) signFlags[x] = static_cast<std::uint8_t>(dog[x] > 0);
  std::fill(signFlags + width, signFlags + padded, 0);
  if (weakFlags != nullptr) {
    for (int x = 0; x < width; ++x) {
      weakFlags[x] = static_cast<std::uint8_t>(dog[x] <= weakLimit && dog[x] >= -weakLimit);
    }
    std::fill(weakFlags + width, weakFlags + padded, 0);
  }
}

// Packs one row of DoG values: sign bit = (d > 0), weak bit = (|d| <= weakLimit). The flag
// loops vectorise; packing then costs one multiply per eight pixels.
void packRow(const std::int32_t* dog, int width, std::int32_t weakLimit, std::uint8_t* signFlags,
             std::uint8_t* weakFlags, std::uint64_t* signs, std::uint64_t* weak) {
  const int padded = (width + 63) / 64 * 64;
  flagRow(dog, width, padded, weakLimit, signFlags, weak != nullptr ? weakFlags : nullptr);
  for (int k = 0; k < padded / 64; ++k) {
    std::uint64_t s = 0;
    std::uint64_t w = 0;
    for (int j = 0; j < 8; ++j) {
      s |= packBytes(signFlags + 64 * k + 8 * j) << (8 * j);
      if (weak != nullptr) w |= packBytes(weakFlags + 64 * k + 8 * j) << (8 * j);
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
    throw InvalidArgument("front end: weak threshold " + formatNumber(weakThreshold) +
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
  // |DoG| <= weakThreshold * scale, in integers. DoG values stay below 255 * 45^4 < 2^31, so a
  // larger limit means the same as INT32_MAX (every pixel weak).
  const double limit =
      std::floor(options_.weakThreshold * static_cast<double>(options_.dog.scale()));
  const std::int32_t weakLimit =
      limit >= static_cast<double>(INT32_MAX) ? INT32_MAX : static_cast<std::int32_t>(limit);
  const auto w = static_cast<std::size_t>(work.width());
  flags_.resize(2 * ((w + 63) / 64 * 64));
  std::uint8_t* signFlags = flags_.data();
  std::uint8_t* weakFlags = signFlags + flags_.size() / 2;
  for (int y = 0; y < work.height(); ++y) {
    packRow(rows_->row(y), work.width(), weakLimit, signFlags, weakFlags, out.signRow(y),
            options_.weakMask ? out.weakRow(y) : nullptr);
  }
}

SignImage SignFrontEnd::process(const GrayView& src) {
  SignImage out;
  process(src, out);
  return out;
}

}  // namespace vsr
