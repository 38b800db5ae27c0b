// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/config/yaml.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "vsrover/core/format.h"

namespace vsr::config {
namespace {

std::string joinPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// What a node holds, for messages; a scalar's text is cut short (a value may be a megabyte).
std::string text(const YAML::Node& n) {
  if (n.IsScalar()) return formatExcerpt(n.Scalar());
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

// "line L, column C" of a mark (both from 1), or "" when the node has none.
std::string position(const YAML::Mark& m) {
  if (m.is_null()) return "";
  return "line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1);
}

template <class T>
T scalar(const Node& n, const char* what) {
  if (!n.yaml().IsScalar()) n.fail(std::string("must be ") + what + ", got " + text(n.yaml()));
  try {
    return n.yaml().as<T>();
  } catch (const YAML::Exception&) {
    n.fail(std::string("must be ") + what + ", got '" + text(n.yaml()) + "'");
  }
}

// Key \p key of map \p map as text. YAML allows any node as a key ({[a, b]: 1}, {? {x: 1}: 2},
// an empty key); none of those names a field, and yaml-cpp's own conversion would throw its
// "bad conversion" without saying which map.
std::string keyText(const Node& map, const YAML::Node& key) {
  if (key.IsScalar()) return key.Scalar();
  const std::string what = key.IsSequence() ? "a list"
                           : key.IsMap()    ? "a map"
                                            : std::string("an empty key");
  const std::string at = position(key.Mark());
  Node(key, map.source(), map.path())
      .fail("has a key that is not a name (" + what + (at.empty() ? "" : " at " + at) +
            "); a key must be a plain name");
}

}  // namespace

Node::Node(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

std::string Node::where() const {
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? source_ : source_ + ":" + std::to_string(m.line + 1);
}

void Node::fail(const std::string& message) const {
  throw ConfigError(where() + ": field '" + (path_.empty() ? std::string("<root>") : path_) + "' " +
                    message);
}

bool Node::has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

Node Node::child(std::string_view key) const {
  if (!node_.IsMap()) fail("must be a map with a field '" + std::string(key) + "'");
  const YAML::Node c = node_[std::string(key)];
  if (!c.IsDefined()) {
    throw ConfigError(where() + ": missing field '" + joinPath(path_, key) + "'");
  }
  return Node(c, source_, joinPath(path_, key));
}

std::vector<Node> Node::elements() const {
  if (!node_.IsSequence()) fail("must be a list, got " + text(node_));
  std::vector<Node> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], source_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> Node::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(keyText(*this, kv.first));
  return out;
}

void Node::allowOnly(std::initializer_list<std::string_view> allowed) const {
  allowOnly(std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void Node::allowOnly(std::span<const std::string_view> allowed) const {
  if (isNull()) return;
  if (!node_.IsMap()) fail("must be a map, got " + text(node_));
  for (const auto& kv : node_) {
    const std::string key = keyText(*this, kv.first);
    bool ok = false;
    for (std::string_view a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const Node bad(kv.first, source_, joinPath(path_, formatExcerpt(key)));
      throw ConfigError(bad.where() + ": unknown field '" + bad.path() + "' (allowed: " + list +
                        ")");
    }
  }
}

template <>
bool Node::as<bool>() const {
  return scalar<bool>(*this, "true or false");
}

template <>
int Node::as<int>() const {
  return scalar<int>(*this, "an integer");
}

template <>
double Node::as<double>() const {
  const double v = scalar<double>(*this, "a number");
  if (!std::isfinite(v)) fail("must be a finite number, got '" + text(node_) + "'");
  return v;
}

template <>
std::string Node::as<std::string>() const {
  return scalar<std::string>(*this, "a string");
}

template <>
std::vector<double> Node::as<std::vector<double>>() const {
  std::vector<double> out;
  for (const Node& e : elements()) out.push_back(e.as<double>());
  return out;
}

template <>
std::vector<int> Node::as<std::vector<int>>() const {
  std::vector<int> out;
  for (const Node& e : elements()) out.push_back(e.as<int>());
  return out;
}

template <>
std::vector<std::string> Node::as<std::vector<std::string>>() const {
  std::vector<std::string> out;
  for (const Node& e : elements()) out.push_back(e.as<std::string>());
  return out;
}

void validated(const Node& n, const std::function<void()>& check) {
  try {
    check();
  } catch (const InvalidArgument& e) {
    throw ConfigError(n.where() + ": in '" + (n.path().empty() ? std::string("<root>") : n.path()) +
                      "': " + e.what());
  }
}

void guarded(const Node& n, const std::function<void()>& body) {
  try {
    body();
  } catch (const Exception&) {
    throw;
  } catch (const YAML::Exception& e) {
    const std::string at = position(e.mark);
    n.fail("could not be read: " + e.msg + (at.empty() ? "" : " (at " + at + ")"));
  } catch (const std::exception& e) {
    n.fail(std::string("could not be read: ") + e.what());
  }
}

Node parse(const std::string& text, const std::string& source) {
  try {
    return Node(YAML::Load(text), source, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) +
                      ": not valid YAML: " + e.msg);
  }
}

Node loadFile(const std::filesystem::path& file) {
  // A folder opens as an empty stream on Linux, which would read as an empty configuration.
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw IoError("configuration file '" + file.string() + "' is a folder, not a YAML file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxFileBytes) {
    throw IoError("configuration file '" + file.string() + "' has " + std::to_string(bytes) +
                  " bytes, more than the " + std::to_string(kMaxFileBytes) +
                  " a configuration may have");
  }
  std::ifstream in(file);
  if (!in) throw IoError("cannot read configuration file '" + file.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), file.string());
}

}  // namespace vsr::config
