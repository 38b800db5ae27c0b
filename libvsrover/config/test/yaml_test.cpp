// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/config/yaml.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover_test/errors.h"

namespace vsr::config {
namespace {

using test::errorOf;

TEST(Yaml, ReadsFrontEndOptionsKeepingDefaultsForAbsentFields) {
  const Node root = parse("front_end:\n  dog: [8, 12]\n  weak_threshold: 2.5\n", "t.yaml");
  FrontEndOptions o;
  read(root.child("front_end"), o);
  EXPECT_EQ(o.dog, (DogOptions{8, 12}));
  EXPECT_DOUBLE_EQ(o.weakThreshold, 2.5);
  ASSERT_TRUE(o.subsample.has_value());
  EXPECT_EQ(*o.subsample, (Size{128, 120}));
  read(parse("subsample: none\ndog: {inner: 6}\n"), o);
  EXPECT_FALSE(o.subsample.has_value());
  EXPECT_EQ(o.dog.inner, 6);
}

TEST(Yaml, ErrorsNameFileLineAndField) {
  FrontEndOptions o;
  const std::string wrongType =
      errorOf([&] { read(parse("a: 1\nfe:\n  dog: [ten, 14]\n", "x.yaml").child("fe"), o); });
  EXPECT_NE(wrongType.find("x.yaml:3"), std::string::npos) << wrongType;
  EXPECT_NE(wrongType.find("fe.dog[0]"), std::string::npos) << wrongType;
  EXPECT_NE(wrongType.find("'ten'"), std::string::npos) << wrongType;

  const std::string unknown = errorOf([&] { read(parse("weak_treshold: 1\n", "y.yaml"), o); });
  EXPECT_NE(unknown.find("unknown field 'weak_treshold'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("weak_threshold"), std::string::npos) << unknown;  // the allowed list

  const std::string range = errorOf([&] { read(parse("dog: [14, 10]\n", "z.yaml"), o); });
  EXPECT_NE(range.find("outer window 10"), std::string::npos) << range;

  const std::string nan = errorOf([&] { read(parse("weak_threshold: .nan\n"), o); });
  EXPECT_NE(nan.find("finite"), std::string::npos) << nan;

  const std::string malformed = errorOf([] { (void)parse("a: [1, 2\nb: 3\n", "m.yaml"); });
  EXPECT_NE(malformed.find("m.yaml"), std::string::npos) << malformed;
  EXPECT_NE(malformed.find("not valid YAML"), std::string::npos) << malformed;

  const std::string missing = errorOf([] { (void)loadFile("/nonexistent/cfg.yaml"); });
  EXPECT_NE(missing.find("/nonexistent/cfg.yaml"), std::string::npos) << missing;
}

// A folder would open as an empty stream and read as an empty configuration; a huge file would
// be read whole before parsing.
TEST(Yaml, AFolderOrAFileBeyondTheLimitIsNotAConfiguration) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vsr_yaml_dir_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string folder = errorOf([&] { (void)loadFile(dir); });
  EXPECT_NE(folder.find("'" + dir.string() + "' is a folder, not a YAML file"), std::string::npos)
      << folder;
  const std::filesystem::path big = dir / "big.yaml";
  {
    std::ofstream out(big, std::ios::binary);
    out << "a: 1\n";
    out.seekp(static_cast<std::streamoff>(kMaxFileBytes));  // sparse: no megabytes written
    out << "#\n";
  }
  const std::string tooBig = errorOf([&] { (void)loadFile(big); });
  EXPECT_NE(tooBig.find("more than the " + std::to_string(kMaxFileBytes)), std::string::npos)
      << tooBig;
  std::filesystem::remove_all(dir);
}

TEST(Yaml, CommandLineForms) {
  EXPECT_EQ(parseSize("32x16"), (Size{32, 16}));
  EXPECT_FALSE(parseSubsample("none").has_value());
  EXPECT_EQ(*parseSubsample("128x120"), (Size{128, 120}));
  EXPECT_EQ(parseDog("10,14"), (DogOptions{10, 14}));
  EXPECT_THROW((void)parseSize("32"), InvalidArgument);
  EXPECT_THROW((void)parseSize("0x5"), InvalidArgument);
  EXPECT_THROW((void)parseDog("14,10"), InvalidArgument);
  EXPECT_THROW((void)parseDog("a,b"), InvalidArgument);
}

TEST(Yaml, WriteThenReadRoundTrips) {
  FrontEndOptions o;
  o.subsample = std::nullopt;
  o.dog = DogOptions{5, 9};
  o.weakThreshold = 0.75;
  YAML::Emitter e;
  write(e, o);
  FrontEndOptions back;
  read(parse(e.c_str()), back);
  EXPECT_FALSE(back.subsample.has_value());
  EXPECT_EQ(back.dog, o.dog);
  EXPECT_DOUBLE_EQ(back.weakThreshold, 0.75);
}

// A YAML key may be any node; none but a scalar names a field. Each is a ConfigError naming the
// file, the map's field and the key's place, never yaml-cpp's own "bad conversion".
TEST(Yaml, KeysThatAreNotNamesAreRefusedWithTheirPlace) {
  const Node root = parse("{[a, b]: 1}", "k.yaml");
  const std::string allow = errorOf<ConfigError>([&] { root.allowOnly({"a", "b"}); });
  EXPECT_NE(allow.find("k.yaml:1"), std::string::npos) << allow;
  EXPECT_NE(allow.find("field '<root>'"), std::string::npos) << allow;
  EXPECT_NE(allow.find("a key that is not a name (a list at line 1, column 2)"), std::string::npos)
      << allow;
  EXPECT_EQ(allow.find("bad conversion"), std::string::npos) << allow;
  const std::string keys = errorOf<ConfigError>([&] { (void)root.keys(); });
  EXPECT_NE(keys.find("a list at line 1, column 2"), std::string::npos) << keys;

  const Node nested = parse("front_end:\n  dog:\n    ? {x: 1}\n    : 2\n", "n.yaml");
  const std::string map = errorOf<ConfigError>([&] {
    FrontEndOptions o;
    read(nested.child("front_end"), o);
  });
  EXPECT_NE(map.find("n.yaml:3"), std::string::npos) << map;
  EXPECT_NE(map.find("field 'front_end.dog'"), std::string::npos) << map;
  EXPECT_NE(map.find("(a map at line 3, column 7)"), std::string::npos) << map;

  const std::string empty =
      errorOf<ConfigError>([] { parse("{~: 1}", "e.yaml").allowOnly({"a"}); });
  EXPECT_NE(empty.find("a key that is not a name (an empty key"), std::string::npos) << empty;
  // A number or a boolean as a key is a scalar: an unknown field like any other.
  const std::string number = errorOf<ConfigError>([] { parse("{1: x}").allowOnly({"a"}); });
  EXPECT_NE(number.find("unknown field '1'"), std::string::npos) << number;
}

TEST(Yaml, ReadingAMapWithAKeyThatIsNotANameFailsAsAConfigError) {
  // The key check is in Node itself: a reader that only asks for its own keys still cannot be
  // fooled into yaml-cpp's exception, and has()/child() look past the odd key.
  const Node root = parse("{[a, b]: 1, weak_threshold: 3}", "r.yaml");
  EXPECT_TRUE(root.has("weak_threshold"));
  EXPECT_FALSE(root.has("a"));
  EXPECT_DOUBLE_EQ(root.child("weak_threshold").as<double>(), 3.0);
  FrontEndOptions o;
  EXPECT_THROW(read(root, o), ConfigError);
}

TEST(Yaml, ListsAndScalarsWhereMapsBelongAreRefused) {
  FrontEndOptions o;
  const std::string list = errorOf<ConfigError>([&] { read(parse("[1, 2]", "l.yaml"), o); });
  EXPECT_NE(list.find("l.yaml:1: field '<root>' must be a map, got a list"), std::string::npos)
      << list;
  const std::string dog = errorOf<ConfigError>([&] { read(parse("dog: [[1], [2]]"), o); });
  EXPECT_NE(dog.find("field 'dog[0]' must be an integer, got a list"), std::string::npos) << dog;
  const std::string tagged =
      errorOf<ConfigError>([&] { read(parse("weak_threshold: !!binary AAEC"), o); });
  EXPECT_NE(tagged.find("must be a number, got 'AAEC'"), std::string::npos) << tagged;
}

TEST(Yaml, MessagesQuoteAnExcerptOfHugeOrBinaryValues) {
  FrontEndOptions o;
  const std::string big(1 << 20, 'x');
  const std::string huge = errorOf<ConfigError>([&] { read(parse("weak_threshold: " + big), o); });
  EXPECT_LT(huge.size(), 300U);
  EXPECT_NE(huge.find("... (1048576 bytes)"), std::string::npos) << huge;
  // An explicit key ("? key"): YAML limits implicit keys to 1024 characters.
  const std::string key = errorOf<ConfigError>([&] { read(parse("? " + big + "\n: 1\n"), o); });
  EXPECT_LT(key.size(), 600U);
  EXPECT_NE(key.find("unknown field 'xxxx"), std::string::npos) << key.substr(0, 200);
  const std::string binary =
      errorOf<ConfigError>([&] { read(parse("weak_threshold: \"\\x01\\xff\""), o); });
  EXPECT_NE(binary.find("\\x01"), std::string::npos) << binary;
}

TEST(Yaml, GuardedTurnsForeignExceptionsIntoConfigErrorsAtTheNode) {
  const Node root = parse("a:\n  b: 1\n", "g.yaml");
  const Node b = root.child("a").child("b");
  const std::string foreign =
      errorOf<ConfigError>([&] { guarded(b, [] { throw std::out_of_range("stoi"); }); });
  EXPECT_NE(foreign.find("g.yaml:2: field 'a.b' could not be read: stoi"), std::string::npos)
      << foreign;
  const std::string yaml =
      errorOf<ConfigError>([&] { guarded(b, [&] { (void)b.yaml().as<std::vector<int>>(); }); });
  EXPECT_NE(yaml.find("field 'a.b' could not be read: bad conversion"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("(at line 2, column 6)"), std::string::npos) << yaml;
  // vsr's own errors pass unchanged.
  EXPECT_EQ(errorOf<InvalidArgument>([&] { guarded(b, [] { throw InvalidArgument("mine"); }); }),
            "mine");
}

TEST(Yaml, HostileDocumentsAreConfigErrors) {
  // Deeper than yaml-cpp's depth guard, an alias without anchor, an unclosed flow: all parse
  // errors with the source's name, never another exception type.
  for (const std::string& text : {std::string(100000, '['), std::string("*nowhere"),
                                  std::string("{a: [1, 2}"), std::string("\xff\xfe\x00\x01", 4)}) {
    try {
      const Node n = parse(text, "h.yaml");
      FrontEndOptions o;
      read(n, o);
      ADD_FAILURE() << "accepted: " << text.substr(0, 20);
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("h.yaml"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vsr::config
