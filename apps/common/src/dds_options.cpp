// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_app/dds_options.h"

namespace vsr::app {

void addProgramOptions(CLI::App& app, transport::ProgramOptions& o) {
  app.add_option("--domain", o.domain, "DDS domain id 0..232 (default: ROS_DOMAIN_ID, else 0)");
  app.add_option("--namespace", o.ns, "ROS 2 namespace of the topics, e.g. rover (default: none)");
  app.add_option("--log-level", o.logLevel, "trace, debug, info, warn, error (default: info)");
  app.add_flag("--print-dds-config", o.printConfig,
               "print the built-in loopback Cyclone DDS configuration and exit (save it and point "
               "CYCLONEDDS_URI at it to connect a ROS 2 system)");
}

void addWorldOptions(CLI::App& app, transport::WorldBackendOptions& o) {
  app.add_option("--world-namespace", o.ns, "namespace of vsr-world's devices (default sim)");
  app.add_option("--world-timeout", o.timeout,
                 "with --backend world: exit with an error when vsr-world's device does not "
                 "answer within this many seconds (default 10)");
}

}  // namespace vsr::app
