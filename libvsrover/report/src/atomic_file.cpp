// SPDX-License-Identifier: GPL-2.0-or-later
#include "atomic_file.h"

#include <atomic>
#include <string>
#include <system_error>
#include <unistd.h>

#include "vsrover/core/error.h"

namespace vsr::report::detail {

namespace fs = std::filesystem;

fs::path writeTarget(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_symlink(path, ec)) return path;
  const fs::path target = fs::weakly_canonical(path, ec);
  return ec ? path : target;
}

fs::path temporaryBeside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  fs::path name = target.filename();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return target.parent_path() / name;
}

void replaceWith(const fs::path& temp, const fs::path& target, const char* what) {
  std::error_code ec;
  // A file that existed keeps its permissions (the rename would give the temporary file's).
  const fs::file_status old = fs::status(target, ec);
  if (!ec && fs::exists(old)) fs::permissions(temp, old.permissions(), ec);
  fs::rename(temp, target, ec);
  if (ec) {
    discard(temp);
    throw IoError(std::string("cannot replace ") + what + " '" + target.string() +
                  "': " + ec.message() + " (the old file, if any, is unchanged)");
  }
}

void discard(const fs::path& temp) noexcept {
  if (temp.empty()) return;
  std::error_code ec;
  fs::remove(temp, ec);  // best effort: nothing more to do when even this fails
}

}  // namespace vsr::report::detail
