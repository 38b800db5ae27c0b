// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Writing whole files (JSON documents, reports, logs): parent folders are created, and every
/// failure is a vsr::IoError naming the path and the reason. (For JSON itself use nlohmann_json
/// and write its dump() with writeTextFile().)
///
/// Writes are atomic: the content goes to a temporary file in the target's folder
/// ("<name>.tmp-<pid>-<n>") that is renamed over the target once complete, so a run that fails
/// midway leaves the old file whole and no temporary file behind (one killed midway leaves the
/// temporary file, never half a target). PNG files (png.h and everything that saves pictures)
/// and CsvWriter go the same way.
///
/// And outputs never replace inputs: a program declares what it reads and writes in FileRoles
/// and calls refuseInputOverwrite() before it writes anything.
///
/// \code
///   vsr::report::FileRoles roles;
///   roles.inputFiles = {reference, image};
///   roles.outputFiles = {surfacePng};
///   vsr::report::refuseInputOverwrite(roles);  // vsr::InvalidArgument naming both paths
/// \endcode
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace vsr::report {

/// What a program reads and writes, for refuseInputOverwrite(). Empty paths are ignored (an
/// option that was not given).
struct FileRoles {
  std::vector<std::filesystem::path> inputFiles;  ///< Files it reads.
  /// Folders whose files it reads (a folder of frames, the folder of frames given one by one).
  std::vector<std::filesystem::path> inputFolders;
  std::vector<std::filesystem::path> outputFiles;  ///< Files it writes.
  /// Folders it writes files into under names of its own (overlay frames, a report folder).
  std::vector<std::filesystem::path> outputFolders;
};

/// Refuses outputs that would replace inputs: an output (file or folder) that is an input (file
/// or folder) — the same path, or the same file reached another way (symbolic links, "." and
/// "..", a hard link) — and two outputs that are the same file. Nothing is created or changed.
/// \throws vsr::InvalidArgument naming both paths, e.g. "output 'cap/manifest.yaml' would
/// replace the input 'cap/manifest.yaml'; give another output path".
void refuseInputOverwrite(const FileRoles& roles);

/// Whether \p a and \p b are the same file or folder: equal once symbolic links, "." and ".."
/// are resolved (whether or not they exist), or one file under two names (a hard link).
[[nodiscard]] bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

/// Creates the folders above \p path if they are missing (nothing to do for a bare file name).
/// \throws vsr::IoError naming the folder when it cannot be created (e.g. a file is in the way).
void createParentDirectories(const std::filesystem::path& path);

/// Writes \p text to \p path (replacing the file atomically; a symbolic link keeps pointing at
/// the new content), creating parent folders first.
/// \throws vsr::IoError naming the path when the folder cannot be made or the file cannot be
/// opened, fully written or renamed into place (the old file is then unchanged).
void writeTextFile(const std::filesystem::path& path, std::string_view text);

/// Same as writeTextFile() for binary content (PNG bytes, ...): no newline translation.
void writeBinaryFile(const std::filesystem::path& path, std::string_view bytes);

}  // namespace vsr::report
