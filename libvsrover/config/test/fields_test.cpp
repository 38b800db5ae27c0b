// SPDX-License-Identifier: GPL-2.0-or-later
// The field table: one declaration per key drives read, write and the allowed-key check.
#include "vsrover/config/fields.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover_test/errors.h"

namespace vsr::config {
namespace {

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<ConfigError>(f);
}

struct Inner {
  int count = 1;
  double scale = 2.0;
  void validate() const {
    if (count < 0) throw InvalidArgument("inner count " + std::to_string(count) + " must be >= 0");
  }
};

struct Band {
  double from = 0.0;
  double speed = 1.0;
};

enum class Mode { kFast, kSlow };

struct Sample {
  bool on = true;
  int n = 3;
  double x = 0.5;
  std::string name = "a";
  Size size{4, 2};
  Point2d at{1.0, 2.0};
  std::optional<double> limit;
  Inner inner;
  std::vector<Band> bands{Band{}};
  Mode mode = Mode::kFast;
  SubpixelMethod subpixel = SubpixelMethod::kEquiangular;
  double px = 0.0, py = 0.0, pz = 0.0;

  void validate() const {
    if (x > 10.0) throw InvalidArgument("x " + std::to_string(static_cast<int>(x)) + " > 10");
  }
  static Sample preset(const std::string& name) {
    if (name != "big") throw InvalidArgument("unknown preset '" + name + "'");
    Sample s;
    s.n = 100;
    s.x = 9.0;
    return s;
  }
};

const Fields<Inner>& innerFields() {
  static const Fields<Inner> table{
      field("count", &Inner::count),
      field("scale", &Inner::scale),
  };
  return table;
}

const Fields<Band>& bandFields() {
  static const Fields<Band> table{
      field("from", &Band::from),
      field("speed", &Band::speed),
  };
  return table;
}

const Fields<Sample>& sampleFields() {
  static const Fields<Sample> table{
      preset<Sample>(),
      field("on", &Sample::on),
      field("n", &Sample::n),
      field("x", &Sample::x),
      field("name", &Sample::name),
      field("size", &Sample::size),
      field("at", &Sample::at),
      field("limit", &Sample::limit),
      field("inner", &Sample::inner, innerFields()),
      field("bands", &Sample::bands, listOf(Flow{bandFields()})),
      field("mode", &Sample::mode, oneOf<Mode>({{"fast", Mode::kFast}, {"slow", Mode::kSlow}})),
      field("subpixel", &Sample::subpixel, subpixelByName),
      spread("p", "[x, y, z]", &Sample::px, &Sample::py, &Sample::pz),
  };
  return table;
}

Sample parsed(const std::string& text) {
  Sample s;
  sampleFields().read(parse(text, "t.yaml"), s);
  return s;
}

constexpr const char* kDefaultText =
    "on: true\n"
    "n: 3\n"
    "x: 0.5\n"
    "name: a\n"
    "size: [4, 2]\n"
    "at: [1, 2]\n"
    "inner:\n"
    "  count: 1\n"
    "  scale: 2\n"
    "bands:\n"
    "  - {from: 0, speed: 1}\n"
    "mode: fast\n"
    "subpixel: equiangular\n"
    "p: [0, 0, 0]\n";

TEST(Fields, ReadsOnlyThePresentFields) {
  const Sample s = parsed("n: 7\ninner: {scale: 4}\nsize: [8, 6]\n");
  EXPECT_EQ(s.n, 7);
  EXPECT_EQ(s.size, (Size{8, 6}));
  EXPECT_DOUBLE_EQ(s.inner.scale, 4.0);
  EXPECT_EQ(s.inner.count, 1);  // absent: kept
  EXPECT_TRUE(s.on);
  EXPECT_DOUBLE_EQ(s.x, 0.5);
  EXPECT_EQ(s.name, "a");
  EXPECT_FALSE(s.limit.has_value());
  ASSERT_EQ(s.bands.size(), 1U);
}

TEST(Fields, AnEmptySectionChangesNothing) {
  Sample s;
  s.n = 42;
  sampleFields().read(parse("section:\n").child("section"), s);
  EXPECT_EQ(s.n, 42);
}

TEST(Fields, WritesEveryFieldInTableOrder) {
  EXPECT_EQ(document(Sample{}, sampleFields()), kDefaultText);
  Sample s;
  s.limit = 1.5;
  const std::string text = document(s, sampleFields());
  EXPECT_NE(text.find("at: [1, 2]\nlimit: 1.5\ninner:"), std::string::npos) << text;
}

TEST(Fields, WriteThenReadRoundTrips) {
  Sample a;
  a.on = false;
  a.n = -4;
  a.x = 0.1;  // not exact in binary: the writer keeps every digit needed
  a.name = "two words";
  a.size = Size{640, 480};
  a.at = Point2d{-0.25, 1e-9};
  a.limit = 2.0 / 3.0;
  a.inner = Inner{5, 0.7};
  a.bands = {Band{6.0, 0.08}, Band{0.0, 0.04}};
  a.mode = Mode::kSlow;
  a.subpixel = SubpixelMethod::kParabola;
  a.px = 1.0 / 3.0;
  a.pz = -7.5;
  const Sample b = parsed(document(a, sampleFields()));
  EXPECT_EQ(b.on, a.on);
  EXPECT_EQ(b.n, a.n);
  EXPECT_EQ(b.x, a.x);
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.size, a.size);
  EXPECT_EQ(b.at, a.at);
  EXPECT_EQ(b.limit, a.limit);
  EXPECT_EQ(b.inner.count, 5);
  EXPECT_EQ(b.inner.scale, 0.7);
  ASSERT_EQ(b.bands.size(), 2U);
  EXPECT_EQ(b.bands[0].speed, 0.08);
  EXPECT_EQ(b.bands[1].from, 0.0);
  EXPECT_EQ(b.mode, Mode::kSlow);
  EXPECT_EQ(b.subpixel, SubpixelMethod::kParabola);
  EXPECT_EQ(b.px, a.px);
  EXPECT_EQ(b.pz, a.pz);
  // Fewer digits: the same text a printf("%g") would give.
  EXPECT_NE(document(a, sampleFields(), 6).find("x: 0.1\n"), std::string::npos);
}

TEST(Fields, UnknownKeysGetTheMessageOfAllowOnly) {
  const std::string text = "n: 1\nnn: 2\n";
  const std::string viaTable = errorOf([&] { (void)parsed(text); });
  const std::vector<std::string_view> keys = sampleFields().keys();
  const std::string viaNode = errorOf([&] { parse(text, "t.yaml").allowOnly(keys); });
  EXPECT_EQ(viaTable, viaNode);
  EXPECT_NE(viaTable.find("t.yaml:2: unknown field 'nn' (allowed: preset, on, n, x,"),
            std::string::npos)
      << viaTable;

  const std::string nested = errorOf([] { (void)parsed("inner:\n  cnt: 1\n"); });
  EXPECT_NE(nested.find("t.yaml:2: unknown field 'inner.cnt' (allowed: count, scale)"),
            std::string::npos)
      << nested;
  const std::string element = errorOf([] { (void)parsed("bands: [{from: 1}, {spd: 2}]\n"); });
  EXPECT_NE(element.find("unknown field 'bands[1].spd'"), std::string::npos) << element;
  const std::string notAMap = errorOf([] { (void)parsed("inner: 3\n"); });
  EXPECT_NE(notAMap.find("field 'inner' must be a map, got 3"), std::string::npos) << notAMap;
}

TEST(Fields, KeysThatAreNotNamesAnywhereInTheTableAreConfigErrors) {
  for (const char* text :
       {"{[a, b]: 1}", "inner: {[count]: 1}", "bands:\n  - {? {from: 1} : 2}\n", "? [n]\n: 1\n"}) {
    const std::string e = errorOf([&] { (void)parsed(text); });
    EXPECT_NE(e.find("t.yaml:"), std::string::npos) << text << ": " << e;
    EXPECT_NE(e.find("a key that is not a name"), std::string::npos) << text << ": " << e;
  }
  const std::string e = errorOf([] { (void)parsed("inner: {[count]: 1}"); });
  EXPECT_NE(e.find("field 'inner'"), std::string::npos) << e;
}

TEST(Fields, ACodecThatThrowsSomethingElseGivesAConfigErrorAtItsField) {
  struct Text {
    std::string value;
  };
  const Fields<Text> table{
      custom<Text>("number",
                   [](const Node& n, Text& t) {
                     t.value = n.as<std::string>();
                     (void)std::stoi(t.value);  // std::invalid_argument for "ten"
                   }),
  };
  Text t;
  const std::string e = errorOf([&] { table.read(parse("number: ten\n", "c.yaml"), t); });
  EXPECT_NE(e.find("c.yaml:1: field 'number' could not be read: stoi"), std::string::npos) << e;
}

TEST(Fields, WrongTypesNameTheFieldAndTheText) {
  const std::string integer = errorOf([] { (void)parsed("x: 1\nn: many\n"); });
  EXPECT_NE(integer.find("t.yaml:2: field 'n' must be an integer, got 'many'"), std::string::npos)
      << integer;
  const std::string size = errorOf([] { (void)parsed("size: [1, 2, 3]\n"); });
  EXPECT_NE(size.find("field 'size' must be [width, height], got a list of 3"), std::string::npos)
      << size;
  const std::string spreadList = errorOf([] { (void)parsed("p: [1, 2]\n"); });
  EXPECT_NE(spreadList.find("field 'p' must be [x, y, z], got a list of 2"), std::string::npos)
      << spreadList;
  const std::string list = errorOf([] { (void)parsed("bands: 4\n"); });
  EXPECT_NE(list.find("field 'bands' must be a list, got 4"), std::string::npos) << list;
  const std::string optional = errorOf([] { (void)parsed("limit: high\n"); });
  EXPECT_NE(optional.find("field 'limit' must be a number, got 'high'"), std::string::npos)
      << optional;
}

TEST(Fields, NamedValues) {
  EXPECT_EQ(parsed("mode: slow\n").mode, Mode::kSlow);
  const std::string oneOfError = errorOf([] { (void)parsed("mode: medium\n"); });
  EXPECT_NE(oneOfError.find("field 'mode' must be one of fast, slow, got 'medium'"),
            std::string::npos)
      << oneOfError;
  EXPECT_EQ(parsed("subpixel: none\n").subpixel, SubpixelMethod::kNone);
  const std::string byNameError = errorOf([] { (void)parsed("subpixel: cubic\n"); });
  EXPECT_NE(byNameError.find("t.yaml:1: in 'subpixel': "), std::string::npos) << byNameError;
  EXPECT_NE(byNameError.find("'cubic'"), std::string::npos) << byNameError;
}

TEST(Fields, ValidatesEachMapItReads) {
  const std::string root = errorOf([] { (void)parsed("n: 1\nx: 11\n"); });
  EXPECT_EQ(root, "t.yaml:1: in '<root>': x 11 > 10");
  const std::string nested = errorOf([] { (void)parsed("n: 1\ninner:\n  count: -1\n"); });
  EXPECT_EQ(nested, "t.yaml:3: in 'inner': inner count -1 must be >= 0");
}

TEST(Fields, OptionalsAreWrittenOnlyWhenSet) {
  EXPECT_EQ(document(Sample{}, sampleFields()).find("limit"), std::string::npos);
  Sample s = parsed("limit: 2.5\n");
  ASSERT_TRUE(s.limit.has_value());
  EXPECT_DOUBLE_EQ(*s.limit, 2.5);
  s = parsed("n: 1\n");
  EXPECT_FALSE(s.limit.has_value());
}

TEST(Fields, ListsReplaceTheWholeList) {
  const Sample s = parsed("bands: [{from: 5}, {speed: 3}]\n");
  ASSERT_EQ(s.bands.size(), 2U);
  EXPECT_DOUBLE_EQ(s.bands[0].from, 5.0);
  EXPECT_DOUBLE_EQ(s.bands[0].speed, 1.0);  // each element starts from the default
  EXPECT_DOUBLE_EQ(s.bands[1].speed, 3.0);
  EXPECT_TRUE(parsed("bands: []\n").bands.empty());
}

TEST(Fields, PresetComesFirstAndTheOtherKeysOverrideIt) {
  const Sample s = parsed("x: 2\npreset: big\n");  // document order does not matter
  EXPECT_EQ(s.n, 100);
  EXPECT_DOUBLE_EQ(s.x, 2.0);
  EXPECT_EQ(document(s, sampleFields()).find("preset"), std::string::npos);  // only read
  const std::string bad = errorOf([] { (void)parsed("preset: small\n"); });
  EXPECT_EQ(bad, "t.yaml:1: in 'preset': unknown preset 'small'");
}

TEST(Fields, RequiredKeys) {
  const Fields<Band> table{required(field("from", &Band::from)), field("speed", &Band::speed)};
  Band b;
  const std::string missing = errorOf([&] { table.read(parse("speed: 2\n", "r.yaml"), b); });
  EXPECT_EQ(missing, "r.yaml:1: missing field 'from'");
  table.read(parse("from: 3\n"), b);
  EXPECT_DOUBLE_EQ(b.from, 3.0);
  const std::string empty =
      errorOf([&] { table.read(parse("band:\n", "e.yaml").child("band"), b); });
  EXPECT_NE(empty.find("field 'band' must be a map with a field 'from'"), std::string::npos)
      << empty;
}

TEST(Fields, TablesComposeIntoSections) {
  // A section holding a member struct's fields beside fields of its own, as a scenario's
  // `rover` section holds the start pose and the drive base.
  struct Outer {
    Inner inner;
    double y = 0.0;
  };
  const Fields<Outer> table =
      Fields<Outer>({field("y", &Outer::y)}, nullptr) + innerFields().at(&Outer::inner);
  EXPECT_EQ(table.keys(), (std::vector<std::string_view>{"y", "count", "scale"}));
  Outer o;
  table.read(parse("count: 4\ny: 1.5\n"), o);
  EXPECT_EQ(o.inner.count, 4);
  EXPECT_DOUBLE_EQ(o.y, 1.5);
  EXPECT_EQ(document(o, table), "y: 1.5\ncount: 4\nscale: 2\n");
  const std::string lifted = errorOf([&] { table.read(parse("count: -2\n", "s.yaml"), o); });
  EXPECT_EQ(lifted, "s.yaml:1: in '<root>': inner count -2 must be >= 0");

  constexpr std::array<std::string_view, 1> kFixed{"count"};
  const Fields<Outer> runtime = table.without(kFixed);
  EXPECT_EQ(runtime.keys(), (std::vector<std::string_view>{"y", "scale"}));
  EXPECT_NE(errorOf([&] { runtime.read(parse("count: 1\n"), o); }).find("unknown field 'count'"),
            std::string::npos);
}

}  // namespace
}  // namespace vsr::config
