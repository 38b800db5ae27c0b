// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What the command-line programs share: argument parsing of the common forms, and a main()
/// wrapper that turns exceptions into messages and exit codes. Programs read images through
/// vsrover/imageio/image_file.h.
#pragma once

#include <functional>
#include <string>

#include "vsrover/core/geometry.h"

namespace vsr::app {

/// Exit codes of every vsrover program.
enum ExitCode : int {
  kExitOk = 0,
  kExitError = 1,  ///< The input was refused or the work failed (message on stderr).
  kExitUsage = 2,  ///< Bad command line.
};

/// Parses "x,y,w,h" (integers, w and h > 0). \throws vsr::InvalidArgument naming the text.
Rect parseRect(const std::string& text);

/// Parses "X,Y" (two numbers). \throws vsr::InvalidArgument naming the text.
Point2d parsePoint(const std::string& text);

/// Runs \p body, printing "<program>: <message>" on stderr for a vsr::Exception (exit 1) or any
/// other std::exception (exit 1, marked internal). Returns body's exit code otherwise.
int runMain(const std::string& program, const std::function<int()>& body);

}  // namespace vsr::app
