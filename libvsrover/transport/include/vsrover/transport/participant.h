// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The DDS domain participant of a vsrover process, on the loopback interface only.
///
/// With no configuration Cyclone DDS picks the first network interface and multicasts on it.
/// vsrover never does: unless CYCLONEDDS_URI is set, every Participant uses the built-in
/// loopback configuration (loopbackConfig(): interface `lo`, no multicast, unicast peer
/// 127.0.0.1, participant index auto), created once per process and domain with
/// dds_create_domain(). When CYCLONEDDS_URI is set, Cyclone reads it (this is how a ROS 2
/// system is connected: give it and vsrover the same file); a file it names that does not exist
/// is reported before Cyclone is asked.
///
/// \code
///   vsr::transport::Participant participant;                 // domain ROS_DOMAIN_ID or 0
///   vsr::transport::Topic<geometry_msgs_msg_dds__Twist_> cmdVel(participant, "rt/cmd_vel");
/// \endcode
#pragma once

#include <memory>
#include <string>

#include <dds/dds.h>

#include "vsrover/core/error.h"

namespace vsr::transport {

/// A DDS call failed; the message names the operation, the topic (if any) and Cyclone's reason.
class DdsError : public Exception {
 public:
  using Exception::Exception;
};

/// The built-in configuration (XML text, `<Domain Id="any">`), the same text as the shipped file
/// libvsrover/transport/config/cyclonedds-loopback.xml.
[[nodiscard]] const std::string& loopbackConfig();

/// Which domain a process joins and how it is configured.
struct DomainOptions {
  /// DDS domain id (0 .. 232), or -1: ROS_DOMAIN_ID from the environment if set, else 0.
  /// Default -1.
  int domainId = -1;
  /// Cyclone XML configuration text to use instead of the built-in loopback one (tests use it
  /// to change settings). Empty (the default): CYCLONEDDS_URI if set, else loopbackConfig().
  std::string config;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
  /// The domain id after applying the -1 rule. \throws vsr::InvalidArgument when ROS_DOMAIN_ID
  /// is set but is not an integer in 0 .. 232.
  [[nodiscard]] int resolvedDomainId() const;
};

/// Checks the CYCLONEDDS_URI environment variable: every file it names (comma-separated list of
/// `file://` URIs or paths; inline `<...>` XML is accepted as is) must exist.
/// \throws DdsError naming the missing file and the variable. Does nothing when it is unset.
void checkCycloneUri();

/// One-line description of the configuration this process's participants use, for logs:
/// "built-in loopback configuration (lo, 127.0.0.1)" or "CYCLONEDDS_URI=...".
[[nodiscard]] std::string configurationSummary(const DomainOptions& options = {});

/// A domain participant (RAII: deleting it deletes every reader, writer and topic made from
/// it). Move-only. Thread-safe as Cyclone's entities are.
class Participant {
 public:
  /// Joins the domain. \throws vsr::InvalidArgument for bad options, DdsError when CYCLONEDDS_URI
  /// names a missing file, when the domain exists in this process with another configuration,
  /// or when Cyclone refuses (the message says which configuration was used).
  explicit Participant(const DomainOptions& options = {});
  ~Participant();
  Participant(Participant&& other) noexcept;
  Participant& operator=(Participant&& other) noexcept;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  [[nodiscard]] dds_entity_t handle() const { return handle_; }
  [[nodiscard]] int domainId() const { return domainId_; }

 private:
  struct DomainRef;
  std::shared_ptr<DomainRef> domain_;  // null when CYCLONEDDS_URI configures the domain
  dds_entity_t handle_ = 0;
  int domainId_ = 0;
};

}  // namespace vsr::transport
