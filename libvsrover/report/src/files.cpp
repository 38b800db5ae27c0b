// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

void writeFile(const std::filesystem::path& path, std::string_view content, const char* what) {
  createParentDirectories(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw IoError(std::string("cannot open ") + what + " '" + path.string() +
                  "' for writing: " + std::strerror(errno));
  }
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) {
    throw IoError(std::string("cannot write ") + what + " '" + path.string() + "' (" +
                  std::to_string(content.size()) + " bytes): " + std::strerror(errno));
  }
}

}  // namespace

void createParentDirectories(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_directory(parent, ec)) return;
  std::filesystem::create_directories(parent, ec);
  if (ec || !std::filesystem::is_directory(parent)) {
    throw IoError("cannot create folder '" + parent.string() + "' for '" + path.string() +
                  "': " + (ec ? ec.message() : std::string("a file of that name is in the way")));
  }
}

void writeTextFile(const std::filesystem::path& path, std::string_view text) {
  writeFile(path, text, "text file");
}

void writeBinaryFile(const std::filesystem::path& path, std::string_view bytes) {
  writeFile(path, bytes, "file");
}

}  // namespace vsr::report
