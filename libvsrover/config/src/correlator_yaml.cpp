// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/config/correlator_yaml.h"

#include <charconv>
#include <string>

namespace vsr::config {
namespace {

bool parseInt(std::string_view s, int& out) {
  const auto* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end;
}

// FrontEndOptions::subsample: [width, height], or "none" for full resolution.
struct SubsampleCodec {
  void read(const Node& n, std::optional<Size>& s) const {
    if (n.yaml().IsScalar() && n.as<std::string>() == "none") {
      s = std::nullopt;
      return;
    }
    const std::vector<int> v = n.as<std::vector<int>>();
    if (v.size() != 2) n.fail("must be [width, height] or none");
    s = Size{v[0], v[1]};
  }
  void write(YAML::Emitter& out, const std::optional<Size>& s) const {
    if (s) {
      config::write(out, *s);
    } else {
      out << "none";
    }
  }
};

// The windows are checked by the options that hold them (which name the field in their message).
const Fields<DogOptions>& dogFields() {
  static const Fields<DogOptions> table(
      {
          field("inner", &DogOptions::inner),
          field("outer", &DogOptions::outer),
      },
      nullptr);
  return table;
}

}  // namespace

void DogCodec::read(const Node& n, DogOptions& d) const {
  if (n.isMap()) {
    dogFields().read(n, d);
    return;
  }
  const std::vector<int> v = fixedList<int>(n, 2, "[inner, outer]");
  d = DogOptions{v[0], v[1]};
}

void DogCodec::write(YAML::Emitter& out, const DogOptions& d) const {
  out << YAML::Flow << YAML::BeginSeq << d.inner << d.outer << YAML::EndSeq;
}

const Fields<FrontEndOptions>& frontEndFields() {
  static const Fields<FrontEndOptions> table{
      field("subsample", &FrontEndOptions::subsample, SubsampleCodec{}),
      field("dog", &FrontEndOptions::dog, DogCodec{}),
      field("weak_threshold", &FrontEndOptions::weakThreshold),
      field("weak_mask", &FrontEndOptions::weakMask),
  };
  return table;
}

const Fields<SearchOptions>& searchFields() {
  static const Fields<SearchOptions> table{
      field("exclusion_radius", &SearchOptions::exclusionRadius),
      field("subpixel", &SearchOptions::subpixel, subpixelByName),
  };
  return table;
}

const Fields<TextureOptions>& textureFields() {
  static const Fields<TextureOptions> table{
      field("min_strong_fraction", &TextureOptions::minStrongFraction),
      field("min_sign_balance", &TextureOptions::minSignBalance),
  };
  return table;
}

void read(const Node& n, FrontEndOptions& o) {
  frontEndFields().read(n, o);
}
void read(const Node& n, SearchOptions& o) {
  searchFields().read(n, o);
}
void read(const Node& n, TextureOptions& o) {
  textureFields().read(n, o);
}
void write(YAML::Emitter& out, const FrontEndOptions& o) {
  frontEndFields().write(out, o);
}
void write(YAML::Emitter& out, const SearchOptions& o) {
  searchFields().write(out, o);
}
void write(YAML::Emitter& out, const TextureOptions& o) {
  textureFields().write(out, o);
}

Size parseSize(const std::string& text) {
  const auto x = text.find('x');
  Size s;
  if (x == std::string::npos || !parseInt(std::string_view(text).substr(0, x), s.width) ||
      !parseInt(std::string_view(text).substr(x + 1), s.height) || s.width <= 0 || s.height <= 0) {
    throw InvalidArgument("size '" + text + "' is not of the form WxH with positive W and H");
  }
  return s;
}

std::optional<Size> parseSubsample(const std::string& text) {
  if (text == "none") return std::nullopt;
  return parseSize(text);
}

DogOptions parseDog(const std::string& text) {
  const auto c = text.find(',');
  DogOptions d;
  if (c == std::string::npos || !parseInt(std::string_view(text).substr(0, c), d.inner) ||
      !parseInt(std::string_view(text).substr(c + 1), d.outer)) {
    throw InvalidArgument("DoG windows '" + text + "' are not of the form A,B (e.g. 10,14)");
  }
  d.validate();
  return d;
}

}  // namespace vsr::config
