// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The console's web page (apps/vsr-operator/web/: HTML, CSS, plain JavaScript), compiled into
/// vsr-operator by embed_web.cmake so that nothing is fetched from anywhere else.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vsr::operatorapp {

struct WebAsset {
  std::string path;  ///< "index.html", "console.js", ...
  const unsigned char* data;
  std::size_t size;
  const char* type;  ///< MIME type.
};

/// Every embedded file.
const std::vector<WebAsset>& webAssets();

}  // namespace vsr::operatorapp
