// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_app/correlator_flags.h"

namespace vsr::app {

void addFrontEndFlags(CLI::App& cli, FrontEndFlags& flags) {
  cli.add_option("--template", flags.templ, "template size WxH in sign-image pixels")
      ->capture_default_str();
  cli.add_option("--subsample", flags.subsample, "area-average to WxH first, or none")
      ->capture_default_str();
  cli.add_option("--dog", flags.dog, "DoG windows A,B (inner, outer)")->capture_default_str();
}

void addDisparitySearchFlags(CLI::App& cli, DisparitySearchFlags& flags) {
  cli.add_option("--max-disparity", flags.maxDisparity, "largest disparity searched, full-res px")
      ->capture_default_str();
  cli.add_option("--min-disparity", flags.minDisparity, "smallest disparity searched, full-res px")
      ->capture_default_str();
  cli.add_option("--vertical-tolerance", flags.verticalTolerance,
                 "largest vertical misalignment searched, full-res rows")
      ->capture_default_str();
}

}  // namespace vsr::app
