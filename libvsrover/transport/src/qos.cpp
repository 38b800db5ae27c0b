// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/qos.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "vsrover/core/error.h"

namespace vsr::transport {
namespace {

void checkSeconds(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0 || value > 3600.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "QosProfile.%s = %g s is outside 0 .. 3600 (0: none)", field,
                  value);
    throw InvalidArgument(buf);
  }
}

dds_qos_t* common(const QosProfile& p) {
  p.validate();
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q,
                       p.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                               : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q, p.durability == Durability::kTransientLocal
                             ? DDS_DURABILITY_TRANSIENT_LOCAL
                             : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, p.depth);
  dds_qset_deadline(q, p.deadline > 0.0 ? toDuration(p.deadline) : DDS_INFINITY);
  dds_qset_liveliness(q,
                      p.liveliness == Liveliness::kManualByTopic ? DDS_LIVELINESS_MANUAL_BY_TOPIC
                                                                 : DDS_LIVELINESS_AUTOMATIC,
                      p.lease > 0.0 ? toDuration(p.lease) : DDS_INFINITY);
  return q;
}

}  // namespace

dds_duration_t toDuration(double seconds) {
  return static_cast<dds_duration_t>(std::llround(seconds * 1e9));
}

void QosProfile::validate() const {
  if (depth < 1 || depth > 1000) {
    throw InvalidArgument("QosProfile.depth = " + std::to_string(depth) + " is outside 1 .. 1000");
  }
  checkSeconds(deadline, "deadline");
  checkSeconds(lease, "lease");
}

std::string QosProfile::describe() const {
  std::string s = reliability == Reliability::kReliable ? "reliable" : "best-effort";
  s += durability == Durability::kTransientLocal ? ", transient-local" : ", volatile";
  s += ", keep-last " + std::to_string(depth);
  char buf[64];
  if (deadline > 0.0) {
    std::snprintf(buf, sizeof buf, ", deadline %.3f s", deadline);
    s += buf;
  }
  if (liveliness == Liveliness::kManualByTopic || lease > 0.0) {
    s += liveliness == Liveliness::kManualByTopic ? ", liveliness manual-by-topic"
                                                  : ", liveliness automatic";
    if (lease > 0.0) {
      std::snprintf(buf, sizeof buf, " %.3f s", lease);
      s += buf;
    }
  }
  return s;
}

Qos Qos::writer(const QosProfile& profile) {
  dds_qos_t* q = common(profile);
  // What rmw_cyclonedds expects: XCDR1 and no automatic dispose of unregistered instances.
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  dds_qset_writer_data_lifecycle(q, false);
  return Qos(q);
}

Qos Qos::reader(const QosProfile& profile) {
  return Qos(common(profile));
}

Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}

Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}

Qos& Qos::operator=(Qos&& other) noexcept {
  if (this != &other) {
    if (qos_ != nullptr) dds_delete_qos(qos_);
    qos_ = std::exchange(other.qos_, nullptr);
  }
  return *this;
}

}  // namespace vsr::transport
