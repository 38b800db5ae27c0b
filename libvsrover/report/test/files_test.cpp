// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/files.h"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/png.h"
#include "vsrover_test/errors.h"
#include "vsrover_test/file_size_limit.h"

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

namespace fs = std::filesystem;

std::string refusal(const FileRoles& roles) {
  return vsr::test::errorOf<InvalidArgument>([&] { refuseInputOverwrite(roles); });
}

// Names of the files in \p dir (no folders), sorted.
std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

using vsr::test::FileSizeLimit;

TEST(OutputGuard, AnOutputThatIsAnInputIsRefusedNamingBoth) {
  const auto dir = testing::freshDir("guardsame");
  writeTextFile(dir / "in.yaml", "a: 1\n");
  const std::string same = refusal({{dir / "in.yaml"}, {}, {dir / "in.yaml"}, {}});
  EXPECT_NE(same.find("output '" + (dir / "in.yaml").string() + "' would replace the input '" +
                      (dir / "in.yaml").string() + "'"),
            std::string::npos)
      << same;
  // Spelt another way: "./x/../x", a trailing ".", a relative path from the folder.
  const fs::path dotted = dir / "sub" / ".." / "." / "in.yaml";
  EXPECT_FALSE(refusal({{dir / "in.yaml"}, {}, {dotted}, {}}).empty());
  fs::create_directories(dir / "sub");
  EXPECT_FALSE(refusal({{dir / "in.yaml"}, {}, {dotted}, {}}).empty());
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const std::string relative = refusal({{dir / "in.yaml"}, {}, {"./sub/../in.yaml"}, {}});
  fs::current_path(cwd);
  EXPECT_NE(relative.find("./sub/../in.yaml"), std::string::npos) << relative;
  // An input that does not exist yet is still an input.
  EXPECT_FALSE(refusal({{dir / "new.csv"}, {}, {dir / "x" / ".." / "new.csv"}, {}}).empty());
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"in.yaml"});  // nothing created
}

TEST(OutputGuard, LinksToAnInputAreRefused) {
  const auto dir = testing::freshDir("guardlink");
  writeTextFile(dir / "frame.jpg", "jpeg");
  fs::create_symlink(dir / "frame.jpg", dir / "link.jpg");
  const std::string link = refusal({{dir / "frame.jpg"}, {}, {dir / "link.jpg"}, {}});
  EXPECT_NE(link.find("(the same path through a link, '.' or '..')"), std::string::npos) << link;
  fs::create_directories(dir / "real");
  fs::create_directory_symlink(dir / "real", dir / "alias");
  EXPECT_FALSE(refusal({{dir / "real" / "f.png"}, {}, {dir / "alias" / "f.png"}, {}}).empty());
  fs::create_hard_link(dir / "frame.jpg", dir / "hard.jpg");
  const std::string hard = refusal({{dir / "frame.jpg"}, {}, {dir / "hard.jpg"}, {}});
  EXPECT_NE(hard.find("(the same file: a hard link)"), std::string::npos) << hard;
  EXPECT_NE(hard.find((dir / "hard.jpg").string()), std::string::npos) << hard;
  EXPECT_NE(hard.find((dir / "frame.jpg").string()), std::string::npos) << hard;
}

TEST(OutputGuard, DifferentFilesPass) {
  const auto dir = testing::freshDir("guarddiff");
  writeTextFile(dir / "a" / "x.png", "1");
  writeTextFile(dir / "b" / "x.png", "2");
  EXPECT_NO_THROW(refuseInputOverwrite(
      {{dir / "a" / "x.png"}, {dir / "a"}, {dir / "b" / "x.png"}, {dir / "b"}}));
  EXPECT_NO_THROW(refuseInputOverwrite({{dir / "a" / "x.png"}, {}, {dir / "a" / "y.png"}, {}}));
  // An output folder inside an input folder, or an output file in it: nothing replaced.
  EXPECT_NO_THROW(
      refuseInputOverwrite({{}, {dir / "a"}, {dir / "a" / "t.csv"}, {dir / "a" / "o"}}));
  EXPECT_NO_THROW(refuseInputOverwrite({{""}, {""}, {""}, {""}}));  // options not given
}

TEST(OutputGuard, AnOutputFolderThatIsAnInputFolderIsRefused) {
  const auto dir = testing::freshDir("guardfolder");
  fs::create_directories(dir / "frames");
  const std::string e = refusal({{}, {dir / "frames"}, {}, {dir / "frames/"}});
  EXPECT_NE(e.find("output folder '" + (dir / "frames/").string() + "' is the input folder '" +
                   (dir / "frames").string() + "'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("would replace or mix with the inputs"), std::string::npos) << e;
}

TEST(OutputGuard, TwoOutputsThatAreOneFileAreRefused) {
  const auto dir = testing::freshDir("guardtwo");
  const std::string e = refusal({{}, {}, {dir / "r.txt", dir / "x" / ".." / "r.txt"}, {}});
  EXPECT_NE(e.find("are the same file"), std::string::npos) << e;
}

TEST(AtomicWrite, AFailedWriteLeavesTheOldFileWholeAndNoTemporaryFile) {
  const auto dir = testing::freshDir("atomicfail");
  writeTextFile(dir / "report.md", "old report\n");
  const std::string big(64 * 1024, 'n');
  {
    const FileSizeLimit limit(4096);
    EXPECT_THROW(writeTextFile(dir / "report.md", big), IoError);
    EXPECT_THROW(writeBinaryFile(dir / "report.md", big), IoError);
  }
  EXPECT_EQ(testing::readFile(dir / "report.md"), "old report\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"report.md"});
  writeTextFile(dir / "report.md", big);  // and it works again without the limit
  EXPECT_EQ(testing::readFile(dir / "report.md"), big);
}

TEST(AtomicWrite, APngThatCannotBeWrittenLeavesTheOldPicture) {
  const auto dir = testing::freshDir("atomicpng");
  GrayImage small(4, 4, 10);
  saveGray(dir / "p.png", small);
  const std::string before = testing::readFile(dir / "p.png");
  GrayImage noise(256, 256);
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x)
      noise(x, y) = static_cast<std::uint8_t>((x * 7919 + y * 104729) % 251);
  }
  {
    const FileSizeLimit limit(before.size() + 100);
    EXPECT_THROW(saveGray(dir / "p.png", noise), IoError);
  }
  EXPECT_EQ(testing::readFile(dir / "p.png"), before);
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"p.png"});
}

TEST(AtomicWrite, AFolderInTheWayIsAnErrorAndStaysAsItWas) {
  const auto dir = testing::freshDir("atomicdir");
  fs::create_directories(dir / "out.json" / "inner");
  try {
    writeTextFile(dir / "out.json", "{}");
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("a folder of that name is in the way"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir / "out.json" / "inner"));
  EXPECT_TRUE(filesIn(dir).empty());
  EXPECT_THROW(CsvWriter(dir / "out.json", {"a"}), IoError);
  EXPECT_TRUE(filesIn(dir).empty());
}

TEST(AtomicWrite, ALinkKeepsPointingAtTheNewContentAndPermissionsStay) {
  const auto dir = testing::freshDir("atomiclink");
  writeTextFile(dir / "real.yaml", "v: 1\n");
  fs::permissions(dir / "real.yaml", fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("real.yaml", dir / "link.yaml");
  writeTextFile(dir / "link.yaml", "v: 2\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link.yaml"));
  EXPECT_EQ(testing::readFile(dir / "real.yaml"), "v: 2\n");
  EXPECT_EQ(fs::status(dir / "real.yaml").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST(AtomicWrite, ACsvOfAFailedRunLeavesTheOldFileAndNoTemporaryFile) {
  const auto dir = testing::freshDir("atomiccsv");
  writeTextFile(dir / "track.csv", "frame,x\n0,1\n");
  fs::path temp;
  try {
    CsvWriter csv(dir / "track.csv", {"frame", "x"});
    csv.row(0, 2.5);
    temp = csv.temporaryPath();
    EXPECT_TRUE(fs::exists(temp));
    EXPECT_EQ(temp.parent_path(), dir);          // beside the target: the rename stays on one disk
    throw IoError("frame 3 could not be read");  // the run fails midway
  } catch (const IoError&) {
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(testing::readFile(dir / "track.csv"), "frame,x\n0,1\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"track.csv"});

  // A write that fails midway (the disk full) is an error and leaves the old file too.
  {
    const FileSizeLimit limit(2048);
    const auto write = [&] {
      CsvWriter csv(dir / "track.csv", {"frame", "x"});
      for (int i = 0; i < 1000; ++i) csv.row(i, 0.5 * i);
      csv.close();
    };
    EXPECT_THROW(write(), IoError);
  }
  EXPECT_EQ(testing::readFile(dir / "track.csv"), "frame,x\n0,1\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"track.csv"});

  // A writer that ends normally replaces the file, with or without close().
  { CsvWriter(dir / "track.csv", {"frame", "x"}).row(0, 3); }
  EXPECT_EQ(testing::readFile(dir / "track.csv"), "frame,x\n0,3\n");
  CsvWriter moved(dir / "other.csv", {"a"});
  moved.row(1);
  CsvWriter target(dir / "dropped.csv", {"b"});
  const fs::path droppedTemp = target.temporaryPath();
  target = std::move(moved);  // the unfinished dropped.csv is abandoned, not half-written
  EXPECT_FALSE(fs::exists(droppedTemp));
  target.close();
  EXPECT_EQ(testing::readFile(dir / "other.csv"), "a\n1\n");
  EXPECT_FALSE(fs::exists(dir / "dropped.csv"));
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"other.csv", "track.csv"}));
}

}  // namespace
}  // namespace vsr::report
