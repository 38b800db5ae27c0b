// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The command-line options the DDS programs share, onto the library's option structs
/// (vsrover/transport/device_program.h holds what the programs do with them).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "vsrover/transport/device_program.h"

namespace vsr::app {

/// Adds --domain, --namespace, --log-level and --print-dds-config to \p app.
void addProgramOptions(CLI::App& app, transport::ProgramOptions& options);

/// Adds --world-namespace and --world-timeout (where a device program finds vsr-world's device
/// with `--backend world`, and how long it waits for it) to \p app.
void addWorldOptions(CLI::App& app, transport::WorldBackendOptions& options);

}  // namespace vsr::app
