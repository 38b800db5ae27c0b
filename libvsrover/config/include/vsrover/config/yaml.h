// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Reading YAML configuration with errors that name the file, line and field.
///
/// Every component has an Options struct with documented defaults; a YAML file maps onto it
/// field by field and may leave fields out (they keep their defaults). Unknown fields are an
/// error (a misspelt "stoping_distance" must not silently keep the default), and so is a value of
/// the wrong type. Errors are vsr::ConfigError with a message like
///
///     track.yaml:7: field 'track.dog.inner' must be an integer, got 'ten'
///
/// \code
///   const vsr::config::Node root = vsr::config::loadFile("track.yaml");
///   vsr::FrontEndOptions fe;
///   vsr::config::read(root.child("front_end"), fe);   // only the fields present
/// \endcode
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "vsrover/core/error.h"

namespace vsr::config {

/// A YAML node that remembers where it came from (file name and dotted field path).
class Node {
 public:
  Node(YAML::Node node, std::string source, std::string path);

  /// File name (or "<string>") the node was parsed from.
  [[nodiscard]] const std::string& source() const { return source_; }
  /// Dotted path of the node from the document root ("" for the root).
  [[nodiscard]] const std::string& path() const { return path_; }
  /// "file:line" of the node, for messages.
  [[nodiscard]] std::string where() const;
  [[nodiscard]] const YAML::Node& yaml() const { return node_; }

  [[nodiscard]] bool isMap() const { return node_.IsMap(); }
  [[nodiscard]] bool isSequence() const { return node_.IsSequence(); }
  [[nodiscard]] bool isNull() const { return !node_.IsDefined() || node_.IsNull(); }
  /// Whether a map has \p key.
  [[nodiscard]] bool has(std::string_view key) const;
  /// Child \p key of a map; vsr::ConfigError naming the field when missing or not a map.
  [[nodiscard]] Node child(std::string_view key) const;
  /// Elements of a sequence; vsr::ConfigError when the node is not a sequence.
  [[nodiscard]] std::vector<Node> elements() const;
  /// Keys of a map in document order. \throws vsr::ConfigError naming the field and the key's
  /// line and column when a key is not a name (a list, a map or an empty key).
  [[nodiscard]] std::vector<std::string> keys() const;

  /// The value converted to \p T (bool, int, double, std::string, std::vector of those).
  /// Numbers must be finite. \throws vsr::ConfigError naming the field and the text found.
  template <class T>
  [[nodiscard]] T as() const;

  /// If the map has \p key, converts it into \p value; otherwise leaves \p value alone.
  template <class T>
  void read(std::string_view key, T& value) const {
    if (has(key)) value = child(key).as<T>();
  }

  /// Throws vsr::ConfigError when the map has a key outside \p allowed (names the key, the
  /// allowed set and the line) or a key that is not a name ({[a, b]: 1}: names the field and the
  /// key's line and column). A null node (an empty section) passes.
  void allowOnly(std::initializer_list<std::string_view> allowed) const;
  void allowOnly(std::span<const std::string_view> allowed) const;

  /// Throws vsr::ConfigError "<where>: field '<path>' <message>" (for range checks).
  [[noreturn]] void fail(const std::string& message) const;

 private:
  YAML::Node node_;
  std::string source_;
  std::string path_;
};

template <>
bool Node::as<bool>() const;
template <>
int Node::as<int>() const;
template <>
double Node::as<double>() const;
template <>
std::string Node::as<std::string>() const;
template <>
std::vector<double> Node::as<std::vector<double>>() const;
template <>
std::vector<int> Node::as<std::vector<int>>() const;
template <>
std::vector<std::string> Node::as<std::vector<std::string>>() const;

/// Runs \p check (an Options struct's validate()) and re-throws its vsr::InvalidArgument as
/// vsr::ConfigError "<file>:<line>: in '<path>': <message>", located at \p n.
void validated(const Node& n, const std::function<void()>& check);

/// Runs \p body, which reads \p n, so that nothing but a vsr::Exception leaves it: an exception
/// of yaml-cpp or another std::exception (a conversion of a custom field) becomes
/// vsr::ConfigError "<where>: field '<path>' could not be read: <what>" (with yaml-cpp's line and
/// column). Fields::read() runs every table through it.
void guarded(const Node& n, const std::function<void()>& body);

/// The largest configuration file loadFile() reads (bytes): every options file, scenario, capture
/// manifest and calibration of the project is under 100 kB.
inline constexpr std::uintmax_t kMaxFileBytes = 16U << 20U;

/// Parses a YAML file. \throws vsr::IoError when it cannot be read, is a folder or is larger than
/// kMaxFileBytes; vsr::ConfigError (with the line) when it is not valid YAML.
Node loadFile(const std::filesystem::path& file);

/// Parses YAML text; \p source names it in messages.
Node parse(const std::string& text, const std::string& source = "<string>");

}  // namespace vsr::config
