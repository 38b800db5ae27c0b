// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Field tables: an Options struct names each YAML key once, and that one list drives reading
/// (only the keys present, in the table's order), the allowed-key check (Node::allowOnly with the
/// table's keys) and writing (every key, through YAML::Emitter).
///
/// \code
///   const Fields<DriveLawOptions>& driveFields() {
///     static const Fields<DriveLawOptions> table{
///         field("steer_gain", &DriveLawOptions::steerGain),      // bool, int, double, string
///         field("bands", &DriveLawOptions::bands,                 // a codec: a list of maps,
///               listOf(Flow{Fields<SpeedBand>{                     // each one {a: 1, b: 2}
///                   field("min_range", &SpeedBand::minRange),
///                   field("speed", &SpeedBand::speed),
///               }})),
///         field("tilt_cue", &DriveLawOptions::tiltCue, tiltCueFields()),  // a nested map
///     };
///     return table;
///   }
///   void read(const Node& n, DriveLawOptions& o) { driveFields().read(n, o); }
///   void write(YAML::Emitter& out, const DriveLawOptions& o) { driveFields().write(out, o); }
/// \endcode
///
/// A *codec* converts one value: an object with `read(const Node&, V&) const` (overrides \p V
/// from the node) and, unless the key is only read, `write(YAML::Emitter&, const V&) const`
/// (writes the value; the table writes the key). `omitted(const V&)` returning true leaves the
/// key out of the output (an unset std::optional). A Fields<V> table is itself a codec (a
/// nested map). Without a codec a member of type \p V is
/// - bool, int, double, std::string, std::vector of those: Node::as<V>() and `out << value`
///   (a vector as a flow list);
/// - Size as [width, height], Point2d as [x, y] (flow lists);
/// - std::optional<T>: as T, written only when set.
/// Any other type needs a codec (a nested struct: its table, e.g. frontEndFields()).
///
/// After a read the table validates the struct through validated(): S::validate() when S has
/// one, or the check given to the constructor (nullptr: none, for tables of a part of a struct
/// and for callers that validate themselves).
#pragma once

#include <concepts>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "vsrover/config/yaml.h"
#include "vsrover/core/geometry.h"

namespace vsr::config {

/// One key of a table over struct \p S.
template <class S>
struct Field {
  std::string_view key;  ///< YAML key (a string literal).
  /// Overrides \p S from the key's node.
  std::function<void(const Node&, S&)> read;
  /// Writes the key and its value, or nothing (an omitted value); empty: the key is only read.
  std::function<void(YAML::Emitter&, const S&)> write;
  /// A missing key is an error ("missing field") instead of keeping the struct's value.
  bool required = false;
};

/// The fields of struct \p S, in document order.
template <class S>
class Fields {
 public:
  /// Run after a read; vsr::InvalidArgument it throws becomes vsr::ConfigError (validated()).
  using Check = std::function<void(const S&)>;

  /// \p fields in document order; a read validates with S::validate() when S has one.
  Fields(std::initializer_list<Field<S>> fields) : fields_(fields) {
    if constexpr (requires(const S& s) { s.validate(); }) {
      checks_.push_back([](const S& s) { s.validate(); });
    }
  }
  /// \p fields in document order; a read runs \p check (nullptr: no check).
  Fields(std::initializer_list<Field<S>> fields, Check check) : fields_(fields) {
    if (check) checks_.push_back(std::move(check));
  }

  /// Refuses keys outside the table (Node::allowOnly), overrides the fields present in map \p n
  /// in table order, then runs the checks. A null node (an empty section) changes nothing, unless
  /// the table has a required key. \throws vsr::ConfigError naming the file, line and field.
  /// Whatever a field's codec throws leaves as vsr::Exception (guarded()).
  void read(const Node& n, S& s) const {
    guarded(n, [&] { readFields(n, s); });
  }

  /// Writes \p s as a map of every written key (block style unless the caller set Flow).
  void write(YAML::Emitter& out, const S& s) const {
    out << YAML::BeginMap;
    for (const Field<S>& f : fields_) {
      if (f.write) f.write(out, s);
    }
    out << YAML::EndMap;
  }

  /// The keys in table order (what allowOnly accepts).
  [[nodiscard]] std::vector<std::string_view> keys() const {
    std::vector<std::string_view> out;
    out.reserve(fields_.size());
    for (const Field<S>& f : fields_) out.push_back(f.key);
    return out;
  }

  /// The same table without \p dropped (e.g. the fields that may not change at run time).
  [[nodiscard]] Fields without(std::span<const std::string_view> dropped) const {
    Fields out = *this;
    std::erase_if(out.fields_, [&](const Field<S>& f) {
      for (std::string_view d : dropped) {
        if (f.key == d) return true;
      }
      return false;
    });
    return out;
  }

  /// This table as a table over \p P whose member \p member is an \p S (its checks too): how a
  /// section that mixes the fields of several structs is put together with operator+.
  template <class P>
  [[nodiscard]] Fields<P> at(S P::*member) const {
    Fields<P> out({}, nullptr);
    for (const Field<S>& f : fields_) {
      Field<P> g{
          f.key, [r = f.read, member](const Node& n, P& p) { r(n, p.*member); }, {}, f.required};
      if (f.write) {
        g.write = [w = f.write, member](YAML::Emitter& e, const P& p) { w(e, p.*member); };
      }
      out.fields_.push_back(std::move(g));
    }
    for (const Check& c : checks_) {
      out.checks_.push_back([c, member](const P& p) { c(p.*member); });
    }
    return out;
  }

  /// The fields of \p a then those of \p b; both tables' checks.
  friend Fields operator+(Fields a, const Fields& b) {
    a.fields_.insert(a.fields_.end(), b.fields_.begin(), b.fields_.end());
    a.checks_.insert(a.checks_.end(), b.checks_.begin(), b.checks_.end());
    return a;
  }

 private:
  template <class>
  friend class Fields;

  void readFields(const Node& n, S& s) const {
    if (n.isNull()) {
      for (const Field<S>& f : fields_) {
        if (f.required) (void)n.child(f.key);  // throws "must be a map with a field ..."
      }
      return;
    }
    const std::vector<std::string_view> allowed = keys();
    n.allowOnly(allowed);
    for (const Field<S>& f : fields_) {
      if (n.has(f.key)) {
        const Node c = n.child(f.key);
        guarded(c, [&] { f.read(c, s); });  // a codec's foreign exception names its field
      } else if (f.required) {
        (void)n.child(f.key);  // throws "missing field"
      }
    }
    for (const Check& check : checks_) validated(n, [&] { check(s); });
  }

  std::vector<Field<S>> fields_;
  std::vector<Check> checks_;
};

// --- Codecs -----------------------------------------------------------------------------------

/// The values of a list of exactly \p count elements of \p T; vsr::ConfigError "must be
/// <shape>, got a list of N" otherwise (\p shape as "[x, y]").
template <class T>
std::vector<T> fixedList(const Node& n, std::size_t count, std::string_view shape) {
  std::vector<T> v = n.as<std::vector<T>>();
  if (v.size() != count) {
    n.fail("must be " + std::string(shape) + ", got a list of " + std::to_string(v.size()));
  }
  return v;
}

/// Size as [width, height] (integers).
void read(const Node& n, Size& s);
void write(YAML::Emitter& out, Size s);
/// Point2d as [x, y].
void read(const Node& n, Point2d& p);
void write(YAML::Emitter& out, Point2d p);

namespace detail {

template <class T>
inline constexpr bool kIsOptional = false;
template <class T>
inline constexpr bool kIsOptional<std::optional<T>> = true;

template <class T>
concept NodeValue = std::same_as<T, bool> || std::same_as<T, int> || std::same_as<T, double> ||
    std::same_as<T, std::string> || std::same_as<T, std::vector<double>> ||
    std::same_as<T, std::vector<int>> || std::same_as<T, std::vector<std::string>>;

template <class V>
inline constexpr bool kNoDefaultCodec = false;

// Free functions, not members of Value: the read()/write() calls below are the Size and
// Point2d overloads above, not Value's members of the same name.
template <class V>
void readValue(const Node& n, V& v) {
  if constexpr (NodeValue<V>) {
    v = n.as<V>();
  } else if constexpr (std::same_as<V, Size> || std::same_as<V, Point2d>) {
    read(n, v);
  } else if constexpr (kIsOptional<V>) {
    typename V::value_type x = v.value_or(typename V::value_type{});
    readValue(n, x);
    v = std::move(x);
  } else {
    static_assert(kNoDefaultCodec<V>, "this member type needs a codec (e.g. its Fields table)");
  }
}

template <class V>
void writeValue(YAML::Emitter& out, const V& v) {
  if constexpr (std::same_as<V, bool> || std::same_as<V, int> || std::same_as<V, double> ||
                std::same_as<V, std::string>) {
    out << v;
  } else if constexpr (NodeValue<V>) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& x : v) out << x;
    out << YAML::EndSeq;
  } else if constexpr (std::same_as<V, Size> || std::same_as<V, Point2d>) {
    write(out, v);
  } else if constexpr (kIsOptional<V>) {
    writeValue(out, *v);
  } else {
    static_assert(kNoDefaultCodec<V>, "this member type needs a codec (e.g. its Fields table)");
  }
}

}  // namespace detail

/// The default codec of a member of type \p V (see the file comment).
template <class V>
struct Value {
  void read(const Node& n, V& v) const { detail::readValue(n, v); }
  void write(YAML::Emitter& out, const V& v) const { detail::writeValue(out, v); }
  [[nodiscard]] bool omitted(const V& v) const {
    if constexpr (detail::kIsOptional<V>) {
      return !v.has_value();
    } else {
      (void)v;
      return false;
    }
  }
};

/// Placeholder for "the member's default codec" (field() resolves it to Value<V>).
struct Default {};

/// Writes \p inner's value in flow style ({a: 1} or [1, 2]); `flow` wraps the default codec.
template <class C = Default>
struct Flow {
  C inner{};
  template <class V>
  void read(const Node& n, V& v) const {
    inner.read(n, v);
  }
  template <class V>
  void write(YAML::Emitter& out, const V& v) const {
    out << YAML::Flow;
    inner.write(out, v);
  }
};
template <class C>
Flow(C) -> Flow<C>;  // Flow{table}
/// The member's default codec, written in flow style: field("texture", &X::texture, flow).
inline constexpr Flow<> flow{};

/// A std::vector of values converted by \p element; a read replaces the whole list (each
/// element starts from a default-constructed value). Written as a block list.
template <class C>
struct ListOf {
  C element{};
  template <class T>
  void read(const Node& n, std::vector<T>& v) const {
    std::vector<T> out;
    for (const Node& e : n.elements()) {
      T x{};
      element.read(e, x);
      out.push_back(std::move(x));
    }
    v = std::move(out);
  }
  template <class T>
  void write(YAML::Emitter& out, const std::vector<T>& v) const requires
      requires(const C& c, YAML::Emitter& o, const T& x) {
    c.write(o, x);
  }
  {
    out << YAML::BeginSeq;
    for (const T& x : v) element.write(out, x);
    out << YAML::EndSeq;
  }
};
template <class C>
ListOf<C> listOf(C element) {
  return ListOf<C>{std::move(element)};
}

/// An enum read with the layer's parse function (its vsr::InvalidArgument becomes a
/// vsr::ConfigError at the node) and written with its name function.
template <class Parse, class Name>
struct ByName {
  Parse parse{};
  Name name{};
  template <class E>
  void read(const Node& n, E& v) const {
    validated(n, [&] { v = parse(n.as<std::string>()); });
  }
  template <class E>
  void write(YAML::Emitter& out, const E& v) const {
    out << std::string(name(v));
  }
};
template <class Parse, class Name>
constexpr ByName<Parse, Name> byName(Parse parse, Name name) {
  return ByName<Parse, Name>{parse, name};
}

/// An enum whose names are listed here (for enums without parse and name functions):
/// vsr::ConfigError "must be one of a, b, c, got 'x'" for another text.
template <class E>
struct OneOf {
  std::vector<std::pair<std::string_view, E>> names;
  void read(const Node& n, E& v) const {
    const std::string s = n.as<std::string>();
    std::string list;
    for (const auto& [name, value] : names) {
      if (s == name) {
        v = value;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    n.fail("must be one of " + list + ", got '" + s + "'");
  }
  void write(YAML::Emitter& out, const E& v) const {
    for (const auto& [name, value] : names) {
      if (v == value) out << std::string(name);
    }
  }
};
template <class E>
OneOf<E> oneOf(std::initializer_list<std::pair<std::string_view, E>> names) {
  return OneOf<E>{names};
}

namespace detail {

template <class V, class C>
auto resolve(C codec) {
  if constexpr (std::same_as<C, Default>) {
    return Value<V>{};
  } else if constexpr (std::same_as<C, Flow<Default>>) {
    return Flow<Value<V>>{};
  } else {
    return codec;
  }
}

}  // namespace detail

// --- Field makers -----------------------------------------------------------------------------

/// Key \p key for member \p member, converted by \p codec (default: see the file comment).
template <class S, class V, class C = Default>
Field<S> field(std::string_view key, V S::*member, C codec = {}) {
  auto c = detail::resolve<V>(std::move(codec));
  Field<S> f{key, [member, c](const Node& n, S& s) { c.read(n, s.*member); }, {}, false};
  if constexpr (requires(YAML::Emitter & out, const V& v) { c.write(out, v); }) {
    f.write = [key, member, c](YAML::Emitter& out, const S& s) {
      if constexpr (requires(const V& v) { c.omitted(v); }) {
        if (c.omitted(s.*member)) return;
      }
      out << YAML::Key << std::string(key) << YAML::Value;
      c.write(out, s.*member);
    };
  }
  return f;
}

/// Key \p key whose value \p read converts onto the whole struct (a value spread over several
/// members, a check against other fields); \p write writes the value, none: the key is only read.
template <class S>
Field<S> custom(std::string_view key, std::function<void(const Node&, S&)> read,
                std::function<void(YAML::Emitter&, const S&)> write = {}) {
  Field<S> f{key, std::move(read), {}, false};
  if (write) {
    f.write = [key, w = std::move(write)](YAML::Emitter& out, const S& s) {
      out << YAML::Key << std::string(key) << YAML::Value;
      w(out, s);
    };
  }
  return f;
}

/// Key \p key whose map is read onto the same struct by another table (a section of a file
/// that groups some fields of the struct).
template <class S>
Field<S> section(std::string_view key, const Fields<S>& table) {
  return custom<S>(
      key, [&table](const Node& n, S& s) { table.read(n, s); },
      [&table](YAML::Emitter& out, const S& s) { table.write(out, s); });
}

/// Key \p key holding a list of numbers, one per member ("[x, y, z]" is \p shape, for messages),
/// written as a flow list.
template <class S, class... M>
requires(std::same_as<M, double S::*>&&...) Field<S> spread(std::string_view key,
                                                            std::string_view shape,
                                                            double S::*first, M... rest) {
  return custom<S>(
      key,
      [shape, first, rest...](const Node& n, S& s) {
        const std::vector<double> v = fixedList<double>(n, 1 + sizeof...(rest), shape);
        std::size_t i = 0;
        s.*first = v[i++];
        ((s.*rest = v[i++]), ...);
      },
      [first, rest...](YAML::Emitter& out, const S& s) {
        out << YAML::Flow << YAML::BeginSeq << s.*first;
        ((out << s.*rest), ...);
        out << YAML::EndSeq;
      });
}

/// \p f as a key that must be present ("missing field '<path>'" otherwise).
template <class S>
Field<S> required(Field<S> f) {
  f.required = true;
  return f;
}

/// Key \p key naming a preset, S::preset(name), that replaces the whole struct; only read, and
/// listed first so that the keys after it override the preset's fields.
template <class S>
Field<S> preset(std::string_view key = "preset") {
  return custom<S>(
      key, [](const Node& n, S& s) { validated(n, [&] { s = S::preset(n.as<std::string>()); }); });
}

// --- Writing ----------------------------------------------------------------------------------

/// Significant digits that read back as the same double (yaml-cpp's default).
inline constexpr int kExactDigits = std::numeric_limits<double>::max_digits10;

/// The YAML document of \p value written by \p codec (e.g. a Fields table), numbers with
/// \p digits significant digits, ending in a newline.
template <class V, class C>
std::string document(const V& value, const C& codec, int digits = kExactDigits) {
  YAML::Emitter out;
  out.SetDoublePrecision(static_cast<std::size_t>(digits));
  codec.write(out, value);
  if (!out.good()) throw ConfigError("cannot write YAML: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace vsr::config
