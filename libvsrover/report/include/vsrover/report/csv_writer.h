// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// CSV tables of numbers and text (RFC 4180 quoting), written row by row.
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
  /// Flush the file after every row (default on) so an interrupted run keeps all rows written
  /// so far. Turn off for very many small rows.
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
  /// Opens (replaces) \p path, creating parent folders, and writes \p header (no header line
  /// when empty). With a header every row must have as many cells.
  /// \throws vsr::IoError naming the path; vsr::InvalidArgument for invalid options.
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header,
            CsvOptions options = {});
  CsvWriter(CsvWriter&&) noexcept = default;
  CsvWriter& operator=(CsvWriter&&) noexcept = default;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  /// Closes the file; errors are swallowed here, so call close() to see them.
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
  /// Flushes and closes; further rows are errors. \throws vsr::IoError on a write error.
  void close();

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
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
  CsvOptions options_;
  std::ofstream out_;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace vsr::report
