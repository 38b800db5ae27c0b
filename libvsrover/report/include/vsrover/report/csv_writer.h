// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// CSV tables of numbers and text (RFC 4180 quoting), written row by row.
///
/// The rows go to a temporary file beside the target ("<name>.tmp-<pid>-<n>", files.h) that
/// replaces the target when the writer closes: a run that fails midway (an exception unwinds
/// past the writer) removes it and leaves the old file whole.
///
/// \code
///   vsr::report::CsvWriter csv("out/run.csv", {"t_s", "range_m", "state"});
///   for (...) csv.row(t, range, state);     // flushed per row by default
///   csv.close();                            // or let the destructor close it
/// \endcode
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace vsr::report {

/// How a CsvWriter formats and writes.
struct CsvOptions {
  /// Fixed number of decimals for floating-point cells (0 .. 17). Default (std::nullopt): the
  /// shortest text that reads back to the same double ("0.1", "1e-07", "2.5").
  std::optional<int> decimals;
  /// Flush the temporary file after every row (default on) so a process that is killed keeps
  /// the rows written so far in it. Turn off for very many small rows.
  bool flushEachRow = true;
  /// Field separator (default ','); must not be '"', '\r' or '\n'.
  char delimiter = ',';
  /// End rows with "\r\n" as RFC 4180 says (default off: "\n", what Unix tools expect).
  bool crlf = false;

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// What a CsvCell takes as a number: any arithmetic type (bool included).
template <class T>
concept CsvNumber = std::is_arithmetic_v<T>;

/// One cell: an integer, a floating-point number or text. Non-finite numbers are written as
/// "nan", "inf" and "-inf" (what numpy, pandas and spreadsheets read back).
class CsvCell {
  using Value = std::variant<std::int64_t, std::uint64_t, double, std::string>;

 public:
  /// Any number; booleans are written as 1 and 0. Implicit, so that csv.row(1, 2.5, "x") works.
  template <CsvNumber T>
  CsvCell(T v) : value_(number(v)) {}                      // NOLINT(google-explicit-constructor)
  CsvCell(std::string v) : value_(std::move(v)) {}         // NOLINT(google-explicit-constructor)
  CsvCell(std::string_view v) : value_(std::string(v)) {}  // NOLINT(google-explicit-constructor)
  CsvCell(const char* v) : value_(std::string(v)) {}       // NOLINT(google-explicit-constructor)

  /// The cell's text, before quoting.
  [[nodiscard]] std::string format(std::optional<int> decimals) const;

 private:
  template <class T>
  static Value number(T v) {
    if constexpr (std::is_same_v<T, bool>) {
      return static_cast<std::int64_t>(v ? 1 : 0);
    } else if constexpr (std::is_floating_point_v<T>) {
      return static_cast<double>(v);
    } else if constexpr (std::is_signed_v<T>) {
      return static_cast<std::int64_t>(v);
    } else {
      return static_cast<std::uint64_t>(v);
    }
  }

  Value value_;
};

/// Writes a CSV file: an optional header line, then rows. Movable, not copyable.
class CsvWriter {
 public:
  /// Opens a temporary file that will replace \p path (parent folders are created) and writes
  /// \p header (no header line when empty). With a header every row must have as many cells.
  /// \throws vsr::IoError naming the path; vsr::InvalidArgument for invalid options.
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header,
            CsvOptions options = {});
  CsvWriter(CsvWriter&& other) noexcept;
  /// Abandons this writer's own unfinished file (see the destructor), then takes \p other's.
  CsvWriter& operator=(CsvWriter&& other) noexcept;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  /// Closes the file like close() and swallows its errors (call close() to see them); but while
  /// an exception unwinds past the writer (the run failed) it removes the temporary file instead,
  /// leaving the old file at path() unchanged.
  ~CsvWriter();

  /// Writes one row from any mix of numbers and strings: csv.row(1, 2.5, "ok").
  template <class... Cells>
  CsvWriter& row(const Cells&... cells) {
    return writeRow(std::vector<CsvCell>{CsvCell(cells)...});
  }
  /// Writes one row.
  /// \throws vsr::SizeError when the cell count differs from the header's; vsr::IoError naming
  /// the path when writing fails (disk full, closed).
  CsvWriter& writeRow(const std::vector<CsvCell>& cells);
  /// Writes one row of numbers.
  CsvWriter& writeNumbers(const std::vector<double>& values);

  void flush();
  /// Flushes, closes and renames the temporary file over path(); further rows are errors.
  /// \throws vsr::IoError on a write or rename error (the temporary file is then removed and
  /// the old file at path() is unchanged).
  void close();
  /// Closes and removes the temporary file, leaving the old file at path() unchanged; further
  /// rows are errors. Never throws.
  void abandon() noexcept;

  /// The file the rows are for.
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// Where the rows are until close() (empty once closed or abandoned).
  [[nodiscard]] const std::filesystem::path& temporaryPath() const { return temp_; }
  [[nodiscard]] std::size_t columns() const { return columns_; }
  /// Data rows written (the header not counted).
  [[nodiscard]] std::size_t rowCount() const { return rows_; }

  /// \p field quoted as RFC 4180 requires: in double quotes, inner quotes doubled, when it holds
  /// the delimiter, a quote, CR or LF; unchanged otherwise.
  static std::string quote(std::string_view field, char delimiter = ',');

 private:
  void writeLine(const std::vector<std::string>& fields);
  void check(const char* what);

  std::filesystem::path path_;
  std::filesystem::path target_;  // path_, or the file it links to
  std::filesystem::path temp_;
  CsvOptions options_;
  std::ofstream out_;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  int uncaught_ = 0;  // std::uncaught_exceptions() at construction: more at destruction = failure
};

}  // namespace vsr::report
