// SPDX-License-Identifier: GPL-2.0-or-later
// What every DDS program shares (device_program.h): the start, event logging, configuration
// sections and the wait-set loop.
#include <algorithm>
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "vsrover/core/error.h"
#include "vsrover/transport/device_program.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {

bool startProgram(const std::string& program, const ProgramOptions& o, DomainOptions& domain) {
  if (o.printConfig) {
    std::cout << loopbackConfig();
    return false;
  }
  auto logger = spdlog::stderr_color_mt(program);
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  const spdlog::level::level_enum level = spdlog::level::from_str(o.logLevel);
  if (level == spdlog::level::off && o.logLevel != "off") {
    throw InvalidArgument("--log-level '" + o.logLevel +
                          "' is not one of trace, debug, info, warn, error, off");
  }
  spdlog::set_level(level);
  validateNamespace(o.ns);
  domain.domainId = o.domain;
  domain.validate();
  installStopSignals();
  spdlog::info("domain {}, namespace '{}', {}", domain.resolvedDomainId(), o.ns,
               configurationSummary(domain));
  return true;
}

EventHandler logEvents() {
  return [](EventLevel level, const std::string& message) {
    if (level == EventLevel::kWarning) {
      spdlog::warn("{}", message);
    } else {
      spdlog::info("{}", message);
    }
  };
}

std::optional<config::Node> configSection(const std::string& file, const char* name) {
  if (file.empty()) return std::nullopt;
  const config::Node root = config::loadFile(file);
  // The device processes may share one file, so every key must name one of their sections: a
  // key that is not a name ({[a, b]: 1}) or a misspelt section ("driv") is refused here, naming
  // the file and its line, instead of leaving the defaults in force without a word.
  if (root.isNull()) return std::nullopt;
  if (!root.isMap()) root.fail("must be a map of sections such as '" + std::string(name) + "'");
  root.allowOnly(kDeviceConfigSections);
  if (!root.has(name)) return std::nullopt;
  return root.child(name);
}

void runLoop(WaitSet& waitset, const std::vector<std::function<double()>>& processors,
             const std::function<bool()>& stop) {
  while (!stopRequested() && !(stop && stop())) {
    double next = 0.05;
    for (const auto& p : processors) next = std::min(next, p());
    waitset.wait(next);
  }
  if (stopRequested()) spdlog::info("signal {}: stopping", stopSignal());
}

}  // namespace vsr::transport
