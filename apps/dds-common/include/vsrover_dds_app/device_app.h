// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What the DDS programs share: options every one of them takes (domain, namespace, log level,
/// printing the loopback configuration), logging of server events, and the single-threaded
/// device loop (wait on a WaitSet, process, until SIGINT/SIGTERM).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/config/yaml.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/topics.h"
#include "vsrover/transport/waitset.h"

namespace vsr::ddsapp {

/// Options every DDS program takes.
struct CommonOptions {
  int domain = -1;          ///< --domain (default: ROS_DOMAIN_ID or 0)
  std::string ns;           ///< --namespace of the device topics (default: none)
  std::string logLevel = "info";
  bool printConfig = false;  ///< --print-dds-config: print the loopback XML and exit
};

/// Adds --domain, --namespace, --log-level and --print-dds-config to \p app.
void addCommonOptions(CLI::App& app, CommonOptions& options);

/// Sets up logging on stderr ("[program] level message") and returns the domain options.
/// Prints the loopback configuration and returns false when --print-dds-config was given.
bool start(const std::string& program, const CommonOptions& options,
           transport::DomainOptions& domain);

/// Logs server events through spdlog.
transport::EventHandler logEvents();

/// Section \p name of the YAML file \p file; std::nullopt when the file is empty (no --config)
/// or has no such section. \throws vsr::IoError, vsr::ConfigError naming the file.
std::optional<config::Node> configSection(const std::string& file, const char* name);

/// Runs until SIGINT or SIGTERM: each pass calls every processor (each returns the seconds until
/// it needs to run again) and waits on \p waitset for at most the smallest of them (and at most
/// 50 ms, to notice the signal). \p stop, if set, is checked too.
void runLoop(transport::WaitSet& waitset, const std::vector<std::function<double()>>& processors,
             const std::function<bool()>& stop = {});

}  // namespace vsr::ddsapp
