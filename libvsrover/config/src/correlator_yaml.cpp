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

// Re-throws a validation error as a ConfigError located at \p n.
template <class F>
void validated(const Node& n, F&& validate) {
  try {
    validate();
  } catch (const InvalidArgument& e) {
    throw ConfigError(n.where() + ": in '" + (n.path().empty() ? "<root>" : n.path()) +
                      "': " + e.what());
  }
}

}  // namespace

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

void read(const Node& n, FrontEndOptions& o) {
  n.allowOnly({"subsample", "dog", "weak_threshold", "weak_mask"});
  if (n.has("subsample")) {
    const Node s = n.child("subsample");
    if (s.yaml().IsScalar() && s.as<std::string>() == "none") {
      o.subsample = std::nullopt;
    } else {
      const std::vector<int> v = s.as<std::vector<int>>();
      if (v.size() != 2) s.fail("must be [width, height] or none");
      o.subsample = Size{v[0], v[1]};
    }
  }
  if (n.has("dog")) {
    const Node d = n.child("dog");
    if (d.isMap()) {
      d.allowOnly({"inner", "outer"});
      d.read("inner", o.dog.inner);
      d.read("outer", o.dog.outer);
    } else {
      const std::vector<int> v = d.as<std::vector<int>>();
      if (v.size() != 2) d.fail("must be [inner, outer]");
      o.dog = DogOptions{v[0], v[1]};
    }
  }
  n.read("weak_threshold", o.weakThreshold);
  n.read("weak_mask", o.weakMask);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, SearchOptions& o) {
  n.allowOnly({"exclusion_radius", "subpixel"});
  n.read("exclusion_radius", o.exclusionRadius);
  if (n.has("subpixel")) {
    const Node s = n.child("subpixel");
    validated(s, [&] { o.subpixel = parseSubpixelMethod(s.as<std::string>()); });
  }
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, TextureOptions& o) {
  n.allowOnly({"min_strong_fraction", "min_sign_balance"});
  n.read("min_strong_fraction", o.minStrongFraction);
  n.read("min_sign_balance", o.minSignBalance);
  validated(n, [&] { o.validate(); });
}

void write(YAML::Emitter& out, const FrontEndOptions& o) {
  out << YAML::BeginMap;
  out << YAML::Key << "subsample";
  if (o.subsample) {
    out << YAML::Value << YAML::Flow << YAML::BeginSeq << o.subsample->width
        << o.subsample->height << YAML::EndSeq;
  } else {
    out << YAML::Value << "none";
  }
  out << YAML::Key << "dog" << YAML::Value << YAML::Flow << YAML::BeginSeq << o.dog.inner
      << o.dog.outer << YAML::EndSeq;
  out << YAML::Key << "weak_threshold" << YAML::Value << o.weakThreshold;
  out << YAML::Key << "weak_mask" << YAML::Value << o.weakMask;
  out << YAML::EndMap;
}

}  // namespace vsr::config
