// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/csv_writer.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(CsvWriter, QuotesAsRfc4180Says) {
  EXPECT_EQ(CsvWriter::quote("plain"), "plain");
  EXPECT_EQ(CsvWriter::quote("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvWriter::quote("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvWriter::quote("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvWriter::quote("cr\r"), "\"cr\r\"");
  EXPECT_EQ(CsvWriter::quote("a;b"), "a;b");
  EXPECT_EQ(CsvWriter::quote("a;b", ';'), "\"a;b\"");
  EXPECT_EQ(CsvWriter::quote(""), "");
}

TEST(CsvWriter, WritesHeaderAndMixedRows) {
  const auto path = testing::freshDir("csv") / "deep" / "run.csv";
  {
    CsvWriter csv(path, {"frame", "range, m", "state"});
    csv.row(1, 2.5, "tracking").row(2u, -0.125, "lost, searching");
    csv.row(static_cast<std::int64_t>(-3), 1e-7, std::string("said \"stop\""));
    EXPECT_EQ(csv.rowCount(), 3U);
    EXPECT_EQ(csv.columns(), 3U);
    csv.close();
  }
  const std::vector<std::string> l = lines(testing::readFile(path));
  ASSERT_EQ(l.size(), 4U);
  EXPECT_EQ(l[0], "frame,\"range, m\",state");
  EXPECT_EQ(l[1], "1,2.5,tracking");
  EXPECT_EQ(l[2], "2,-0.125,\"lost, searching\"");
  EXPECT_EQ(l[3], "-3,1e-07,\"said \"\"stop\"\"\"");
}

TEST(CsvWriter, NumbersReadBackExactlyOrWithFixedDecimals) {
  const auto dir = testing::freshDir("csvnum");
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      6.02214076e23,
                                      -2.0,
                                      std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity()};
  {
    CsvWriter csv(dir / "shortest.csv", {});
    csv.writeNumbers(values);
  }
  const std::vector<std::string> l = lines(testing::readFile(dir / "shortest.csv"));
  ASSERT_EQ(l.size(), 1U);
  std::istringstream fields(l[0]);
  std::size_t i = 0;
  for (std::string f; std::getline(fields, f, ','); ++i) {
    ASSERT_LT(i, values.size());
    const double back = std::strtod(f.c_str(), nullptr);
    if (std::isnan(values[i])) {
      EXPECT_EQ(f, "nan");
      EXPECT_TRUE(std::isnan(back));
    } else {
      EXPECT_EQ(back, values[i]) << f;  // shortest round-trip text
    }
  }
  EXPECT_EQ(i, values.size());

  CsvOptions fixed;
  fixed.decimals = 3;
  fixed.delimiter = ';';
  fixed.crlf = true;
  {
    CsvWriter csv(dir / "fixed.csv", {"a", "b"}, fixed);
    csv.row(1.0 / 3.0, 2);
  }
  EXPECT_EQ(testing::readFile(dir / "fixed.csv"), "a;b\r\n0.333;2\r\n");
}

TEST(CsvWriter, RowsAreOnDiskInTheTemporaryFileUntilTheWriterCloses) {
  const auto path = testing::freshDir("csvflush") / "live.csv";
  CsvWriter csv(path, {"t", "v"});
  csv.row(0.5, 1);
  csv.row(1.0, 2);
  // A killed process would leave what is on disk now, beside a target it never touched.
  EXPECT_EQ(testing::readFile(csv.temporaryPath()), "t,v\n0.5,1\n1,2\n");
  EXPECT_FALSE(std::filesystem::exists(path));
  csv.close();
  EXPECT_EQ(testing::readFile(path), "t,v\n0.5,1\n1,2\n");
  EXPECT_TRUE(csv.temporaryPath().empty());

  CsvOptions buffered;
  buffered.flushEachRow = false;
  CsvWriter b(path.parent_path() / "buffered.csv", {"x"}, buffered);
  b.row(7);
  b.flush();
  EXPECT_EQ(testing::readFile(b.temporaryPath()), "x\n7\n");
}

TEST(CsvWriter, ErrorsNameTheFile) {
  const auto dir = testing::freshDir("csverr");
  CsvWriter csv(dir / "a.csv", {"one", "two"});
  try {
    csv.row(1);
    FAIL() << "no SizeError";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv"), std::string::npos) << e.what();
  }
  csv.close();
  EXPECT_THROW(csv.row(1, 2), IoError);

  const auto bad = dir / "a.csv" / "b.csv";
  try {
    CsvWriter w(bad, {"x"});
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  CsvOptions o;
  o.decimals = 18;
  EXPECT_THROW(CsvWriter(dir / "c.csv", {}, o), InvalidArgument);
  o = CsvOptions{};
  o.delimiter = '"';
  EXPECT_THROW(CsvWriter(dir / "c.csv", {}, o), InvalidArgument);
}

}  // namespace
}  // namespace vsr::report
