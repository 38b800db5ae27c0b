// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Run-time parameters of a process over DDS. A parameter set is a YAML document that maps onto
/// the process's options (vsrover/config/yaml.h rules: unknown keys and out-of-range values are
/// errors); the process answers each set with a ParameterStatus naming the revision, whether it
/// was accepted, why not, and the parameters in force. A refused set changes nothing.
///
/// Both topics are latched (transient-local): a process that starts or restarts gets the latest
/// set from a writer that still exists, and a client sees the latest answer.
///
/// \code
///   ParameterServer params(participant, "", "drive", [&](const config::Node& root) {
///     DriveServerOptions next = server.options();
///     readRuntimeParameters(root, next);   // throws vsr::ConfigError / InvalidArgument
///     server.setOptions(next);
///     return describe(next);               // YAML of the parameters in force
///   }, describe(server.options()));
///   ... loop: params.process();
///
///   ParameterClient client(participant, "", "drive");
///   ParameterAnswer a = client.set("max_speed: 0.05\n", 2.0);
/// \endcode
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "vsrover/config/yaml.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/event.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"

namespace vsr::transport {

/// A process's answer to a parameter set.
struct ParameterAnswer {
  std::uint32_t revision = 0;  ///< The set answered (0: the start-up parameters).
  bool accepted = false;
  std::string message;        ///< Why it was refused; empty when accepted.
  std::string effectiveYaml;  ///< Parameters in force.
};

/// The process side. No message ends the process: a set that is not YAML, does not fit the
/// options (a key that is not a name, a list where a map belongs, a megabyte string, binary
/// bytes, an alias without anchor) or makes \p Apply throw anything at all is refused, with the
/// reason in the answer, and counted (refused()); the parameters in force stay as they were.
class ParameterServer {
 public:
  /// Applies a parsed set (throwing vsr::Exception to refuse it; any other exception refuses it
  /// too) and returns the YAML of the parameters in force afterwards.
  using Apply = std::function<std::string(const config::Node& root)>;

  /// Subscribes to parametersTopic(ns, node) and publishes the start-up answer (revision 0,
  /// accepted, \p initialYaml). \throws DdsError, vsr::InvalidArgument (namespace).
  ParameterServer(const Participant& participant, std::string_view ns, std::string_view node,
                  Apply apply, const std::string& initialYaml, EventHandler events = {});
  /// A condition to attach to the process's WaitSet.
  [[nodiscard]] dds_entity_t dataCondition() const { return reader_.dataCondition(); }
  /// Handles waiting parameter sets; returns how many were handled.
  int process();
  [[nodiscard]] const ParameterAnswer& last() const { return last_; }
  /// Sets accepted and refused since the start (the start-up answer not counted).
  [[nodiscard]] std::uint64_t accepted() const { return acceptedCount_; }
  [[nodiscard]] std::uint64_t refused() const { return refusedCount_; }

 private:
  void answer(const ParameterAnswer& a);
  std::string node_;
  Apply apply_;
  EventHandler events_;
  Topic<ParametersMsg> setTopic_;
  Topic<ParameterStatusMsg> statusTopic_;
  Reader<ParametersMsg> reader_;
  Writer<ParameterStatusMsg> writer_;
  ParameterAnswer last_;
  std::uint32_t applied_ = 0;
  std::uint64_t acceptedCount_ = 0;
  std::uint64_t refusedCount_ = 0;
};

/// The client side (operator tools, tests).
class ParameterClient {
 public:
  ParameterClient(const Participant& participant, std::string_view ns, std::string_view node);
  /// Publishes \p yaml with the next revision and waits up to \p timeoutSeconds for its answer.
  /// Returns std::nullopt on timeout. \throws DdsError.
  std::optional<ParameterAnswer> set(const std::string& yaml, double timeoutSeconds);
  /// The latest answer seen (start-up answer included), waiting up to \p timeoutSeconds for one.
  std::optional<ParameterAnswer> latest(double timeoutSeconds);

 private:
  void drain();
  Topic<ParametersMsg> setTopic_;
  Topic<ParameterStatusMsg> statusTopic_;
  Writer<ParametersMsg> writer_;
  Reader<ParameterStatusMsg> reader_;
  std::optional<ParameterAnswer> latest_;
  std::uint32_t written_ = 0;
};

}  // namespace vsr::transport
