// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <system_error>
#include <utility>

#include "atomic_file.h"

#include "vsrover/core/error.h"
#include "vsrover/report/files.h"

namespace vsr::report {
namespace {

std::string formatDouble(double v, std::optional<int> decimals) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[400];  // fixed notation of 1e308 with 17 decimals fits
  const std::to_chars_result r =
      decimals ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, *decimals)
               : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

void CsvOptions::validate() const {
  if (decimals && (*decimals < 0 || *decimals > 17)) {
    throw InvalidArgument("CsvOptions::decimals " + std::to_string(*decimals) +
                          " is outside 0 .. 17");
  }
  if (delimiter == '"' || delimiter == '\r' || delimiter == '\n') {
    throw InvalidArgument("CsvOptions::delimiter must not be a double quote, CR or LF");
  }
}

std::string CsvCell::format(std::optional<int> decimals) const {
  if (const auto* i = std::get_if<std::int64_t>(&value_)) return std::to_string(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&value_)) return std::to_string(*u);
  if (const auto* d = std::get_if<double>(&value_)) return formatDouble(*d, decimals);
  return std::get<std::string>(value_);
}

std::string CsvWriter::quote(std::string_view field, char delimiter) {
  if (field.find_first_of(std::string{delimiter, '"', '\r', '\n'}) == std::string_view::npos) {
    return std::string(field);
  }
  std::string out;
  out.reserve(field.size() + 2);
  out += '"';
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header,
                     CsvOptions options)
    : path_(path),
      options_(options),
      columns_(header.size()),
      uncaught_(std::uncaught_exceptions()) {
  options_.validate();
  createParentDirectories(path_);
  target_ = detail::writeTarget(path_);
  std::error_code ec;
  if (std::filesystem::is_directory(target_, ec)) {
    throw IoError("cannot write CSV file '" + path_.string() +
                  "': a folder of that name is in the way");
  }
  temp_ = detail::temporaryBeside(target_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const std::string why = std::strerror(errno);
    temp_.clear();
    throw IoError("cannot open CSV file '" + path_.string() + "' for writing: " + why);
  }
  if (!header.empty()) {
    try {
      writeLine(header);
      check("write the header of");
      if (options_.flushEachRow) flush();
    } catch (...) {
      abandon();
      throw;
    }
  }
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)),
      target_(std::move(other.target_)),
      temp_(std::exchange(other.temp_, {})),
      options_(other.options_),
      out_(std::move(other.out_)),
      columns_(other.columns_),
      rows_(other.rows_),
      uncaught_(other.uncaught_) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    abandon();
    path_ = std::move(other.path_);
    target_ = std::move(other.target_);
    temp_ = std::exchange(other.temp_, {});
    options_ = other.options_;
    out_ = std::move(other.out_);
    columns_ = other.columns_;
    rows_ = other.rows_;
    uncaught_ = other.uncaught_;
  }
  return *this;
}

CsvWriter::~CsvWriter() {
  if (!out_.is_open()) return;
  if (std::uncaught_exceptions() > uncaught_) {
    abandon();  // the run failed: the old file stays
    return;
  }
  try {
    close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): destructors must not throw; close() reports
  }
}

void CsvWriter::abandon() noexcept {
  try {
    if (out_.is_open()) out_.close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): closing a file we throw away
  }
  detail::discard(temp_);
  temp_.clear();
}

void CsvWriter::check(const char* what) {
  if (!out_) {
    throw IoError(std::string("cannot ") + what + " CSV file '" + path_.string() + "'" +
                  (out_.is_open() ? std::string(": ") + std::strerror(errno)
                                  : std::string(": it is closed")));
  }
}

void CsvWriter::writeLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += options_.delimiter;
    line += quote(fields[i], options_.delimiter);
  }
  line += options_.crlf ? "\r\n" : "\n";
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
}

CsvWriter& CsvWriter::writeRow(const std::vector<CsvCell>& cells) {
  if (!out_.is_open()) {
    throw IoError("cannot write to CSV file '" + path_.string() + "': it is closed");
  }
  if (columns_ > 0 && cells.size() != columns_) {
    throw SizeError("CSV file '" + path_.string() + "': row " + std::to_string(rows_ + 1) +
                    " has " + std::to_string(cells.size()) + " cells, the header " +
                    std::to_string(columns_));
  }
  std::vector<std::string> fields;
  fields.reserve(cells.size());
  for (const CsvCell& c : cells) fields.push_back(c.format(options_.decimals));
  writeLine(fields);
  if (options_.flushEachRow) out_.flush();
  check("write a row to");
  ++rows_;
  return *this;
}

CsvWriter& CsvWriter::writeNumbers(const std::vector<double>& values) {
  std::vector<CsvCell> cells;
  cells.reserve(values.size());
  for (double v : values) cells.emplace_back(v);
  return writeRow(cells);
}

void CsvWriter::flush() {
  if (!out_.is_open()) return;
  out_.flush();
  check("flush");
}

void CsvWriter::close() {
  if (!out_.is_open()) return;
  out_.flush();
  if (!out_) {
    const std::string why = std::strerror(errno);
    abandon();
    throw IoError("cannot flush CSV file '" + path_.string() + "': " + why +
                  " (the old file, if any, is unchanged)");
  }
  out_.close();
  if (out_.fail()) {
    abandon();
    throw IoError("cannot close CSV file '" + path_.string() +
                  "' (the old file, if any, is unchanged)");
  }
  detail::replaceWith(std::exchange(temp_, {}), target_, "CSV file");
}

}  // namespace vsr::report
