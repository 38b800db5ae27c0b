// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What the command-line programs share: argument parsing of the common forms, and a main()
/// wrapper that turns exceptions into messages and exit codes. Programs read images through
/// vsrover/imageio/image_file.h.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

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

/// Parses the command line into \p app's options. Returns the exit code when the program ends
/// here: kExitOk after --help, kExitUsage after a bad command line (CLI11's message on stderr);
/// std::nullopt when the program goes on. CLI11's own exit codes (100 and above) never reach the
/// shell: every program exits 2 on a bad command line, as docs/running.md says.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

/// A CLI11 check that the option's text is a finite number within [lo, hi] (CLI::Range lets
/// "nan" through: every comparison with NaN is false). Its message names the range.
CLI::Validator finiteWithin(double lo, double hi);

/// Runs \p body, printing "<program>: <message>" on stderr for a vsr::Exception or a
/// std::filesystem::filesystem_error (exit 1), or any other std::exception (exit 1, marked
/// internal). Returns body's exit code otherwise.
int runMain(const std::string& program, const std::function<int()>& body);

}  // namespace vsr::app
