// SPDX-License-Identifier: GPL-2.0-or-later
// The subcommands of vsr-sim. Each file adds one: it registers its options on a CLI11
// subcommand and sets the function that runs it. Adding one means a new file with an
// add<Name>Command() and a line in main.cpp.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace vsr::simapp {

/// The subcommand's body, run after parsing; returns the exit code.
using Action = std::function<int()>;

/// `vsr-sim render SCENARIO.yaml -o DIR [--frames N] [--map]`.
void addRenderCommand(CLI::App& app, Action& action);
/// `vsr-sim capture-calibration [--scenario S] -o DIR [--targets 12] [--seed N]`.
void addCaptureCalibrationCommand(CLI::App& app, Action& action);
/// `vsr-sim run SCENARIO.yaml [--preset paper|default] [--out DIR]` (run.cpp).
void addRunCommand(CLI::App& app, Action& action);
/// `vsr-sim batch [--seeds N] [--presets default,paper] [--out DIR]` (batch.cpp).
void addBatchCommand(CLI::App& app, Action& action);

}  // namespace vsr::simapp
