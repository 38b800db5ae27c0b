// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What the command-line programs share: image loading with clear errors, argument parsing of
/// the common forms, and a main() wrapper that turns exceptions into messages and exit codes.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "vsrover/core/geometry.h"

namespace vsr::app {

/// Exit codes of every vsrover program.
enum ExitCode : int {
  kExitOk = 0,
  kExitError = 1,  ///< The input was refused or the work failed (message on stderr).
  kExitUsage = 2,  ///< Bad command line.
};

/// Loads an image file as 8-bit grey. \throws vsr::IoError naming the path and whether the file
/// is missing, not a regular file, or not a readable image.
cv::Mat loadGray(const std::filesystem::path& path);

/// Parses "x,y,w,h" (integers, w and h > 0). \throws vsr::InvalidArgument naming the text.
Rect parseRect(const std::string& text);

/// Parses "X,Y" (two numbers). \throws vsr::InvalidArgument naming the text.
Point2d parsePoint(const std::string& text);

/// Runs \p body, printing "<program>: <message>" on stderr for a vsr::Exception (exit 1) or any
/// other std::exception (exit 1, marked internal). Returns body's exit code otherwise.
int runMain(const std::string& program, const std::function<int()>& body);

}  // namespace vsr::app
