// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/files.h"

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

TEST(Files, WriteTextFileCreatesFoldersAndReplacesContent) {
  const auto dir = testing::freshDir("files");
  const auto path = dir / "a" / "b" / "summary.json";
  writeTextFile(path, "{\"range_m\": 1.9}\n");
  EXPECT_EQ(testing::readFile(path), "{\"range_m\": 1.9}\n");
  writeTextFile(path, "short");
  EXPECT_EQ(testing::readFile(path), "short");
  writeBinaryFile(dir / "bin", std::string_view("\0\r\n\xff", 4));
  EXPECT_EQ(testing::readFile(dir / "bin"), std::string("\0\r\n\xff", 4));
}

TEST(Files, FailuresNameThePath) {
  const auto dir = testing::freshDir("fileserr");
  writeTextFile(dir / "plain", "x");
  const auto bad = dir / "plain" / "child.txt";
  try {
    writeTextFile(bad, "y");
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  // A folder where the file should be.
  try {
    writeTextFile(dir, "y");
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(createParentDirectories("bare-name.txt"));
}

}  // namespace
}  // namespace vsr::report
