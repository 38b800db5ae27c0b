// SPDX-License-Identifier: GPL-2.0-or-later
// Test isolation for DDS: every test process picks a random domain id and a namespace of its
// own, so tests running at the same time on this machine never see each other's samples.
#pragma once

#include <cstdlib>
#include <random>
#include <string>
#include <unistd.h>

#include "vsrover/transport/participant.h"

namespace vsr::transport::test {

/// A domain id in 1 .. 230, the same for the whole test process.
inline int testDomain() {
  static const int id = [] {
    std::random_device rd;
    return 1 + static_cast<int>(rd() % 230U);
  }();
  return id;
}

/// A namespace unique to this process ("t<pid>").
inline std::string testNamespace() {
  return "t" + std::to_string(::getpid());
}

/// Participant options for tests: the test domain, the built-in loopback configuration
/// (CYCLONEDDS_URI is cleared for the test process).
inline DomainOptions testDomainOptions() {
  ::unsetenv("CYCLONEDDS_URI");
  DomainOptions o;
  o.domainId = testDomain();
  return o;
}

}  // namespace vsr::transport::test
