// SPDX-License-Identifier: GPL-2.0-or-later
#include "children.h"

#include <utility>

#include <spdlog/spdlog.h>

namespace vsr::launch {

namespace tr = vsr::transport;

Children::Children(std::filesystem::path logDir, const LaunchOptions& o)
    : logDir_(std::move(logDir)), options_(o) {}

Children::~Children() {
  teardown();
}

void Children::start(const std::string& name, std::vector<std::string> args) {
  if (options_.domain >= 0) {
    args.push_back("--domain");
    args.push_back(std::to_string(options_.domain));
  }
  args.push_back("--log-level");
  args.push_back(options_.logLevel);
  ProcessRecord r;
  r.name = name;
  r.log = logDir_ / (name + ".log");
  r.out = logDir_ / (name + ".stdout");
  tr::SpawnOptions so;
  so.args = std::move(args);
  so.stderrFile = r.log;
  so.stdoutFile = r.out;
  tr::Subprocess p = tr::Subprocess::spawn(tr::findProgram(options_.binDir, name), so);
  r.pid = p.pid();
  spdlog::info("started {} (pid {}), log {}", name, r.pid, r.log.string());
  records_.push_back(r);
  procs_.push_back(std::move(p));
}

std::optional<std::string> Children::ended() {
  for (std::size_t i = 0; i < procs_.size(); ++i) {
    if (!procs_[i].running()) {
      records_[i].exitCode = procs_[i].exitCode().value_or(-1);
      return records_[i].name + " (pid " + std::to_string(records_[i].pid) + ") exited with code " +
             std::to_string(records_[i].exitCode) + " (log " + records_[i].log.string() + ")";
    }
  }
  return std::nullopt;
}

void Children::teardown() {
  for (std::size_t k = procs_.size(); k-- > 0;) {
    if (procs_[k].running()) {
      records_[k].exitCode = procs_[k].terminate(5.0);
      spdlog::info("{} (pid {}) ended: exit code {}", records_[k].name, records_[k].pid,
                   records_[k].exitCode);
    } else if (procs_[k].exitCode()) {
      records_[k].exitCode = *procs_[k].exitCode();
    }
  }
}

}  // namespace vsr::launch
