// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Writing whole files (JSON documents, reports, logs): parent folders are created, and every
/// failure is a vsr::IoError naming the path and the reason. (For JSON itself use nlohmann_json
/// and write its dump() with writeTextFile().)
#pragma once

#include <filesystem>
#include <string_view>

namespace vsr::report {

/// Creates the folders above \p path if they are missing (nothing to do for a bare file name).
/// \throws vsr::IoError naming the folder when it cannot be created (e.g. a file is in the way).
void createParentDirectories(const std::filesystem::path& path);

/// Writes \p text to \p path (replacing the file), creating parent folders first.
/// \throws vsr::IoError naming the path when the folder cannot be made or the file cannot be
/// opened or fully written.
void writeTextFile(const std::filesystem::path& path, std::string_view text);

/// Same as writeTextFile() for binary content (PNG bytes, ...): no newline translation.
void writeBinaryFile(const std::filesystem::path& path, std::string_view bytes);

}  // namespace vsr::report
