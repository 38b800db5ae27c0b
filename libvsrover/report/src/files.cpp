// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "atomic_file.h"

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& path, std::string_view content, const char* what) {
  createParentDirectories(path);
  const fs::path target = detail::writeTarget(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) {
    throw IoError(std::string("cannot write ") + what + " '" + path.string() +
                  "': a folder of that name is in the way");
  }
  const fs::path temp = detail::temporaryBeside(target);
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw IoError(std::string("cannot open ") + what + " '" + path.string() +
                  "' for writing: " + std::strerror(errno));
  }
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) {
    const int error = errno;
    detail::discard(temp);
    throw IoError(std::string("cannot write ") + what + " '" + path.string() + "' (" +
                  std::to_string(content.size()) + " bytes): " + std::strerror(error) +
                  " (the old file, if any, is unchanged)");
  }
  detail::replaceWith(temp, target, what);
}

// \p p absolute, with symbolic links, "." and ".." resolved as far as it exists and the rest
// made lexically normal; no trailing separator.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  fs::path r = fs::weakly_canonical(a, ec);
  if (ec) r = a.lexically_normal();
  if (r.has_relative_path() && r.filename().empty()) r = r.parent_path();
  return r;
}

struct Role {
  const fs::path* path;
  bool folder;
};

// Why output \p o may not be written where input \p i is, naming both and how they are the same.
std::string replaces(const Role& o, const Role& i) {
  std::string how;
  if (o.path->lexically_normal() != i.path->lexically_normal()) {
    how = resolved(*o.path) == resolved(*i.path) ? " (the same path through a link, '.' or '..')"
                                                 : " (the same file: a hard link)";
  }
  const std::string out =
      std::string(o.folder ? "output folder '" : "output '") + o.path->string() + "'";
  const std::string in =
      std::string(i.folder ? "the input folder '" : "the input '") + i.path->string() + "'" + how;
  if (o.folder || i.folder) {
    return out + " is " + in + ": the outputs would replace or mix with the inputs";
  }
  return out + " would replace " + in;
}

}  // namespace

bool sameFile(const fs::path& a, const fs::path& b) {
  if (resolved(a) == resolved(b)) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

void refuseInputOverwrite(const FileRoles& roles) {
  std::vector<Role> inputs;
  std::vector<Role> outputs;
  for (const fs::path& p : roles.inputFiles) inputs.push_back({&p, false});
  for (const fs::path& p : roles.inputFolders) inputs.push_back({&p, true});
  for (const fs::path& p : roles.outputFiles) outputs.push_back({&p, false});
  for (const fs::path& p : roles.outputFolders) outputs.push_back({&p, true});
  for (const Role& o : outputs) {
    if (o.path->empty()) continue;
    for (const Role& i : inputs) {
      if (i.path->empty() || !sameFile(*o.path, *i.path)) continue;
      throw InvalidArgument(replaces(o, i) + "; give another output path");
    }
  }
  for (std::size_t a = 0; a < roles.outputFiles.size(); ++a) {
    for (std::size_t b = a + 1; b < roles.outputFiles.size(); ++b) {
      const fs::path& x = roles.outputFiles[a];
      const fs::path& y = roles.outputFiles[b];
      if (x.empty() || y.empty() || !sameFile(x, y)) continue;
      throw InvalidArgument("outputs '" + x.string() + "' and '" + y.string() +
                            "' are the same file: one would replace the other; give two paths");
    }
  }
}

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
