// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The correlator's command-line flags, spelled and documented once for every program that
/// correlates sign images (vsr-match, vsr-range, vsr-calibrate): the front end (--subsample,
/// --template, --dog) and the stereo search band (--max-disparity, --min-disparity,
/// --vertical-tolerance). The values stay text until the program parses them with
/// vsrover/config/correlator_yaml.h, so that a bad value is refused naming the flag.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace vsr::app {

/// The front end's flags as given. Defaults are the paper's settings.
struct FrontEndFlags {
  std::string subsample = "128x120";  ///< --subsample WxH or "none".
  std::string templ = "32x32";        ///< --template WxH in sign-image pixels.
  std::string dog = "10,14";          ///< --dog A,B (inner, outer box windows).
};

/// The stereo search band's flags as given (full-resolution pixels and rows).
struct DisparitySearchFlags {
  double maxDisparity = 256.0;     ///< --max-disparity.
  double minDisparity = -8.0;      ///< --min-disparity.
  double verticalTolerance = 8.0;  ///< --vertical-tolerance.
};

/// Adds --template, --subsample and --dog to \p cli, writing into \p flags.
void addFrontEndFlags(CLI::App& cli, FrontEndFlags& flags);

/// Adds --max-disparity, --min-disparity and --vertical-tolerance to \p cli.
void addDisparitySearchFlags(CLI::App& cli, DisparitySearchFlags& flags);

}  // namespace vsr::app
