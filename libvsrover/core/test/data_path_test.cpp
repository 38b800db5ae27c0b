// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/data_path.h"

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr {
namespace {
namespace fs = std::filesystem;

TEST(DataPath, FindsInOrderAndNamesEveryFolderWhenMissing) {
  const fs::path root = fs::temp_directory_path() / "vsr_data_path_test";
  fs::remove_all(root);
  fs::create_directories(root / "a");
  fs::create_directories(root / "b");
  std::ofstream(root / "b" / "x.png") << "b";
  std::ofstream(root / "a" / "x.png") << "a";
  DataPath p;
  p.append(root / "b");
  p.prepend(root / "a");
  EXPECT_EQ(p.find("x.png"), root / "a" / "x.png");
  EXPECT_EQ(p.find((root / "b" / "x.png").string()), root / "b" / "x.png");  // absolute
  try {
    (void)p.find("missing.png");
    FAIL();
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("missing.png"), std::string::npos) << msg;
    EXPECT_NE(msg.find((root / "a").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find((root / "b").string()), std::string::npos) << msg;
  }
  EXPECT_THROW((void)p.find(""), IoError);
  fs::remove_all(root);
}

TEST(DataPath, StandardPathHonoursVsrDataPath) {
  const fs::path root = fs::temp_directory_path() / "vsr_data_path_env";
  fs::create_directories(root);
  std::ofstream(root / "only_here.txt") << "1";
  ::setenv("VSR_DATA_PATH", ("/nonexistent:" + root.string()).c_str(), 1);
  EXPECT_EQ(DataPath::standard().find("only_here.txt"), root / "only_here.txt");
  ::unsetenv("VSR_DATA_PATH");
  fs::remove_all(root);
}

}  // namespace
}  // namespace vsr
