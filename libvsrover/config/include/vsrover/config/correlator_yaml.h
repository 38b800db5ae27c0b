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

#include "vsrover/config/fields.h"
#include "vsrover/config/yaml.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/correlate/texture.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr::config {

/// The field tables (vsrover/config/fields.h), for tables that nest these options.
const Fields<FrontEndOptions>& frontEndFields();
const Fields<SearchOptions>& searchFields();
const Fields<TextureOptions>& textureFields();

/// Codec of DoG windows: [inner, outer] or {inner: 10, outer: 14}; written as [inner, outer]. The
/// windows are validated with the options that hold them.
struct DogCodec {
  void read(const Node& n, DogOptions& d) const;
  void write(YAML::Emitter& out, const DogOptions& d) const;
};

/// Codec of a SubpixelMethod by name (equiangular, parabola, none).
inline constexpr auto subpixelByName = byName(parseSubpixelMethod, subpixelMethodName);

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
void write(YAML::Emitter& out, const SearchOptions& o);
void write(YAML::Emitter& out, const TextureOptions& o);

}  // namespace vsr::config
