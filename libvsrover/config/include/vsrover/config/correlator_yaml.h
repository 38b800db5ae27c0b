// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// YAML mapping of the correlator's options (signal/ and correlate/ know nothing of YAML).
///
/// \code{.yaml}
///   subsample: [128, 120]     # or "none" (full resolution)
///   dog: [10, 14]             # inner, outer window (pixels of the subsampled image)
///   weak_threshold: 0.5       # grey levels
///   weak_mask: true
/// \endcode
/// Search options: `exclusion_radius: 0`, `subpixel: equiangular|parabola|none`.
/// Texture options: `min_strong_fraction: 0.5`, `min_sign_balance: 0.3`.
#pragma once

#include <yaml-cpp/yaml.h>

#include "vsrover/config/yaml.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/correlate/texture.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr::config {

/// Overrides the fields of \p o present in map \p n, then validates (vsr::ConfigError naming the
/// field for a bad value).
void read(const Node& n, FrontEndOptions& o);
void read(const Node& n, SearchOptions& o);
void read(const Node& n, TextureOptions& o);

/// Parses "WxH" (e.g. "128x120") or "none" (std::nullopt) as used on command lines.
/// \throws vsr::InvalidArgument naming the text.
std::optional<Size> parseSubsample(const std::string& text);
/// Parses "WxH" (e.g. "32x32"). \throws vsr::InvalidArgument naming the text.
Size parseSize(const std::string& text);
/// Parses "A,B" (e.g. "10,14") as DoG windows, validated. \throws vsr::InvalidArgument.
DogOptions parseDog(const std::string& text);

/// Writes \p o as a YAML map (the same keys read() accepts).
void write(YAML::Emitter& out, const FrontEndOptions& o);

}  // namespace vsr::config
