// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Finding data files by name (textures, sample images, scenarios): a caller's own folder, the
/// project's data/ folder, and the folders of the Debian data packages (docs/references.md,
/// section 4).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsr {

/// An ordered list of folders searched for data files.
///
/// The standard path is, in order: the caller's first folder (when given); each entry of
/// `$VSR_DATA_PATH` (colon-separated); the project's data/ and data/textures/ folders; under
/// `$VSR_DEBIAN_DATA_DIR`, the build's configured data cache (scripts/setup.sh extracts
/// python3-skimage and opencv-doc there) and `/` (installed packages): the skimage data folder
/// and the opencv-doc examples folder; then `$VSR_VISP_IMAGES_DIR` and the visp-images-data
/// folder. So a scenario can say `file: gravel.png` and find skimage's gravel texture.
class DataPath {
 public:
  /// An empty path (finds absolute names only).
  DataPath() = default;
  /// The standard search path; \p firstDir (may be empty, e.g. the folder of a scenario file)
  /// is searched first.
  static DataPath standard(const std::filesystem::path& firstDir = {});

  /// Adds \p folder in front of the others.
  void prepend(const std::filesystem::path& folder);
  /// Adds \p folder after the others.
  void append(const std::filesystem::path& folder);
  [[nodiscard]] const std::vector<std::filesystem::path>& folders() const { return folders_; }

  /// The first existing regular file \p name in the folders (or \p name itself when it is an
  /// absolute path to an existing file).
  /// \throws vsr::IoError naming the file and every folder searched.
  [[nodiscard]] std::filesystem::path find(const std::string& name) const;

 private:
  std::vector<std::filesystem::path> folders_;
};

}  // namespace vsr
