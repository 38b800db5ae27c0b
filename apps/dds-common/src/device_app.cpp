// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_dds_app/device_app.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "vsrover/core/error.h"
#include "vsrover/transport/process.h"

namespace vsr::ddsapp {

void addCommonOptions(CLI::App& app, CommonOptions& o) {
  app.add_option("--domain", o.domain, "DDS domain id 0..232 (default: ROS_DOMAIN_ID, else 0)");
  app.add_option("--namespace", o.ns, "ROS 2 namespace of the topics, e.g. rover (default: none)");
  app.add_option("--log-level", o.logLevel, "trace, debug, info, warn, error (default: info)");
  app.add_flag("--print-dds-config", o.printConfig,
               "print the built-in loopback Cyclone DDS configuration and exit (save it and point "
               "CYCLONEDDS_URI at it to connect a ROS 2 system)");
}

bool start(const std::string& program, const CommonOptions& o, transport::DomainOptions& domain) {
  if (o.printConfig) {
    std::cout << transport::loopbackConfig();
    return false;
  }
  auto logger = spdlog::stderr_color_mt(program);
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  const spdlog::level::level_enum level = spdlog::level::from_str(o.logLevel);
  if (level == spdlog::level::off && o.logLevel != "off") {
    throw InvalidArgument("--log-level '" + o.logLevel + "' is not one of trace, debug, info, warn, error, off");
  }
  spdlog::set_level(level);
  transport::validateNamespace(o.ns);
  domain.domainId = o.domain;
  domain.validate();
  transport::installStopSignals();
  spdlog::info("domain {}, namespace '{}', {}", domain.resolvedDomainId(), o.ns,
               transport::configurationSummary(domain));
  return true;
}

transport::EventHandler logEvents() {
  return [](transport::EventLevel level, const std::string& message) {
    if (level == transport::EventLevel::kWarning) {
      spdlog::warn("{}", message);
    } else {
      spdlog::info("{}", message);
    }
  };
}

std::optional<config::Node> configSection(const std::string& file, const char* name) {
  if (file.empty()) return std::nullopt;
  const config::Node root = config::loadFile(file);
  if (!root.isMap() || !root.has(name)) return std::nullopt;
  return root.child(name);
}

void runLoop(transport::WaitSet& waitset, const std::vector<std::function<double()>>& processors,
             const std::function<bool()>& stop) {
  while (!transport::stopRequested() && !(stop && stop())) {
    double next = 0.05;
    for (const auto& p : processors) next = std::min(next, p());
    waitset.wait(next);
  }
  if (transport::stopRequested()) spdlog::info("signal {}: stopping", transport::stopSignal());
}

}  // namespace vsr::ddsapp
