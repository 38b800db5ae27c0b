// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// vsr-operator's HTTP API onto the console (vsrover/console/console.h): GET /api/state,
/// /api/truth, /api/image.jpg, /api/template.jpg, /api/panorama/N.jpg and the commands as
/// POST /api/designate, /api/approach, /api/stop, /api/estop, /api/estop/reset, /api/look,
/// /api/parameters, /api/sequence (docs/operator.md).
///
/// What it guarantees, whatever a page or a script sends:
///  - a request body is kept up to HttpOptions::maxBodyBytes and no further (with or without a
///    Content-Length, chunked or not, compressed or not): a larger one is 413 with a message
///    naming the limit, and nothing of it is parsed (the rest is read and dropped, up to 64 MiB
///    more, so that a client still sending gets the answer; a longer one is cut off);
///  - malformed input is 400 with a short JSON error naming the field or query parameter
///    ({"error": "..."}; a command's also {"queued": false, "message": "..."}); unknown paths
///    are 404, other methods 405;
///  - no response carries an exception's type name or a library's what(): an unexpected
///    failure is 500 "internal error" and its details go to the console's log;
///  - the body is parsed (JSON) in the HTTP thread, before the console is called, so the
///    console's lock is never held while the operator's input is read;
///  - text that is not UTF-8 (a rover's message may quote what it was sent) is replaced by
///    U+FFFD in the JSON, not a failure of every GET /api/state.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include <httplib.h>

#include "vsrover/console/console.h"

namespace vsr::operatorapp {

/// The HTTP API's limits (vsr-operator's command line).
struct HttpOptions {
  /// Largest request body read (bytes, 1024 .. 16777216; --max-body-bytes). Default 65536: a
  /// parameter set or a sequence is well under 4 KiB.
  std::size_t maxBodyBytes = 65536;
  /// \throws vsr::InvalidArgument naming the option and its range.
  void validate() const;
};

/// Adds the API's routes to \p server, its body limit, and the error and exception handlers
/// that give every failure a short JSON body (see the file comment). The page's own files are
/// added by the caller (GET routes; the handlers here do not shadow them). \p console must
/// outlive \p server's handling. \throws vsr::InvalidArgument (options).
void addApiRoutes(httplib::Server& server, console::Console& console, const HttpOptions& options);

/// \p text as an index when all of it is decimal digits and the value fits; none otherwise.
[[nodiscard]] std::optional<std::size_t> parseIndex(std::string_view text);

}  // namespace vsr::operatorapp
