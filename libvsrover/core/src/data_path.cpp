// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/data_path.h"

#include <cstdlib>
#include <string_view>

#include "vsrover/core/error.h"

namespace vsr {
namespace fs = std::filesystem;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? std::string() : std::string(v);
}

void addPackageFolders(DataPath& p, const fs::path& root) {
  p.append(root / "usr/lib/python3/dist-packages/skimage/data");
  p.append(root / "usr/share/doc/opencv-doc/examples/data");
}

}  // namespace

DataPath DataPath::standard(const fs::path& firstDir) {
  DataPath p;
  if (!firstDir.empty()) p.append(firstDir);
  const std::string list = env("VSR_DATA_PATH");
  std::string_view rest(list);
  while (!rest.empty()) {
    const auto colon = rest.find(':');
    const std::string_view item = rest.substr(0, colon);
    if (!item.empty()) p.append(fs::path(std::string(item)));
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  p.append(fs::path(VSR_SOURCE_DATA_DIR));
  p.append(fs::path(VSR_SOURCE_DATA_DIR) / "textures");
  if (const std::string d = env("VSR_DEBIAN_DATA_DIR"); !d.empty()) addPackageFolders(p, d);
  addPackageFolders(p, fs::path(VSR_DEFAULT_DEBIAN_DATA_DIR));
  addPackageFolders(p, fs::path("/"));
  if (const std::string d = env("VSR_VISP_IMAGES_DIR"); !d.empty()) p.append(d);
  p.append(fs::path(VSR_DEFAULT_VISP_IMAGES_DIR));
  return p;
}

void DataPath::prepend(const fs::path& folder) {
  folders_.insert(folders_.begin(), folder);
}

void DataPath::append(const fs::path& folder) {
  folders_.push_back(folder);
}

fs::path DataPath::find(const std::string& name) const {
  std::error_code ec;
  const fs::path n(name);
  if (name.empty()) throw IoError("data file name is empty");
  if (n.is_absolute()) {
    if (fs::is_regular_file(n, ec)) return n;
    throw IoError("data file '" + name + "' does not exist");
  }
  std::string tried;
  for (const fs::path& folder : folders_) {
    const fs::path candidate = folder / n;
    if (fs::is_regular_file(candidate, ec)) return candidate;
    tried += "\n  " + folder.string();
  }
  throw IoError("data file '" + name +
                "' not found (for the Debian-packaged textures run scripts/setup.sh, or set "
                "VSR_DEBIAN_DATA_DIR or VSR_DATA_PATH); searched:" +
                tried);
}

}  // namespace vsr
