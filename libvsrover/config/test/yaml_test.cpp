// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/config/yaml.h"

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

}  // namespace
}  // namespace vsr::config
