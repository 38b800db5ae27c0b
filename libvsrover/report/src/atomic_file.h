// SPDX-License-Identifier: GPL-2.0-or-later
// Private: replacing a file atomically. Content goes to a temporary file beside the target (same
// folder, so the same file system) and is renamed over it only once it is complete: a run that
// fails or is killed midway leaves the old file whole.
#pragma once

#include <filesystem>

namespace vsr::report::detail {

/// The file a write of \p path replaces: \p path itself, or the file the symbolic link \p path
/// points to (so that the link keeps pointing at the new content).
std::filesystem::path writeTarget(const std::filesystem::path& path);

/// A new name beside \p target for its temporary file: "<name>.tmp-<pid>-<n>".
std::filesystem::path temporaryBeside(const std::filesystem::path& target);

/// Renames \p temp over \p target (which keeps its permissions if it existed). On failure removes
/// \p temp and throws vsr::IoError naming \p target (\p what says what it is: "text file", "CSV
/// file").
void replaceWith(const std::filesystem::path& temp, const std::filesystem::path& target,
                 const char* what);

/// Removes \p temp if it exists; never throws (for destructors and error paths).
void discard(const std::filesystem::path& temp) noexcept;

}  // namespace vsr::report::detail
