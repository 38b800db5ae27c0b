// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/topics.h"

#include <cctype>

#include "vsrover/core/error.h"

namespace vsr::transport {

void validateNamespace(std::string_view ns) {
  bool wordStart = true;
  for (std::size_t i = 0; i < ns.size(); ++i) {
    const auto c = static_cast<unsigned char>(ns[i]);
    const bool ok =
        c == '/' ? !wordStart && i + 1 < ns.size()
                 : (std::isalnum(c) != 0 || c == '_') && !(wordStart && std::isdigit(c) != 0);
    if (!ok) {
      throw InvalidArgument("namespace '" + std::string(ns) +
                            "' is not a ROS 2 namespace (words of letters, digits and '_' "
                            "separated by single '/', no leading or trailing '/')");
    }
    wordStart = c == '/';
  }
}

std::string topicName(std::string_view ns, std::string_view relative) {
  validateNamespace(ns);
  std::string name = "rt/";
  if (!ns.empty()) {
    name += ns;
    name += '/';
  }
  name += relative;
  return name;
}

std::string parametersTopic(std::string_view ns, std::string_view node) {
  return topicName(ns, "vsrover/" + std::string(node) + "/parameters");
}

std::string parameterStatusTopic(std::string_view ns, std::string_view node) {
  return topicName(ns, "vsrover/" + std::string(node) + "/parameter_status");
}

QosProfile commandWriterQos(double deadline) {
  QosProfile q;
  q.reliability = Reliability::kReliable;
  q.depth = 1;
  q.deadline = deadline;
  q.liveliness = Liveliness::kManualByTopic;
  q.lease = deadline;
  q.validate();
  return q;
}

QosProfile commandReaderQos(double deadline, bool requireDeadline) {
  QosProfile q;
  q.reliability = Reliability::kReliable;
  q.depth = 1;
  q.deadline = requireDeadline ? deadline : 0.0;
  q.liveliness = Liveliness::kAutomatic;
  q.lease = 0.0;
  q.validate();
  return q;
}

QosProfile stateQos() {
  return QosProfile{};
}

QosProfile stateQos(int depth) {
  QosProfile q = stateQos();
  q.depth = depth;
  q.validate();
  return q;
}

QosProfile sensorQos() {
  QosProfile q;
  q.reliability = Reliability::kBestEffort;
  return q;
}

QosProfile latchedQos() {
  QosProfile q;
  q.durability = Durability::kTransientLocal;
  return q;
}

}  // namespace vsr::transport
