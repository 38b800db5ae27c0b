// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Running a program as a user would, for command-line tests: exit status and what it printed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsr::test {

/// What a finished program left: its exit status (128 + signal when killed; -1 when it could
/// not be started) and its standard output and error.
struct ProcessResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs \p program with \p args (posix_spawn, this process's environment), waits for it and
/// returns its status and output (captured through temporary files).
ProcessResult runProgram(const std::string& program, const std::vector<std::string>& args);

/// The whole contents of a file ("" when it cannot be read).
std::string readFile(const std::filesystem::path& path);

}  // namespace vsr::test
