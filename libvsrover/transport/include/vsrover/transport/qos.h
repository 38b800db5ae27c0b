// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Quality-of-service profiles as plain values (docs/topics.md lists the one each topic uses).
///
/// Writers made by vsrover always add what ROS 2 (rmw_cyclonedds) expects on the wire: data
/// representation XCDR1 and autodispose off. Readers accept what ROS 2 writers send.
#pragma once

#include <string>

#include <dds/dds.h>

namespace vsr::transport {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class Liveliness { kAutomatic, kManualByTopic };

/// The QoS of one reader or writer.
struct QosProfile {
  Reliability reliability = Reliability::kReliable;  ///< Default reliable.
  Durability durability = Durability::kVolatile;     ///< Default volatile.
  int depth = 1;                                     ///< KEEP_LAST depth (1 .. 1000). Default 1.
  /// Deadline period (s, 0 .. 3600; 0: none). A writer offers it (it promises a sample at least
  /// this often); a reader requests it (it matches only writers offering as much). Default 0.
  double deadline = 0.0;
  Liveliness liveliness = Liveliness::kAutomatic;  ///< Default automatic.
  /// Liveliness lease (s, 0 .. 3600; 0: infinite). Default 0.
  double lease = 0.0;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
  /// "reliable, volatile, keep-last 1, deadline 0.300 s, liveliness manual-by-topic 0.300 s".
  [[nodiscard]] std::string describe() const;
};

/// An owned dds_qos_t (RAII, move-only).
class Qos {
 public:
  /// Writer QoS of \p profile, plus XCDR1 and autodispose off. \throws vsr::InvalidArgument.
  static Qos writer(const QosProfile& profile);
  /// Reader QoS of \p profile. \throws vsr::InvalidArgument.
  static Qos reader(const QosProfile& profile);
  ~Qos();
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  [[nodiscard]] const dds_qos_t* get() const { return qos_; }

 private:
  explicit Qos(dds_qos_t* qos) : qos_(qos) {}
  dds_qos_t* qos_ = nullptr;
};

/// Seconds to a DDS duration (0 and below: DDS_INFINITY is NOT implied; callers choose).
[[nodiscard]] dds_duration_t toDuration(double seconds);

}  // namespace vsr::transport
