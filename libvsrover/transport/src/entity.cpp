// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/entity.h"

#include <chrono>
#include <thread>
#include <utility>

namespace vsr::transport {
namespace {

bool pollUntil(double timeoutSeconds, const auto& done) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(timeoutSeconds > 0.0 ? timeoutSeconds : 0.0);
  while (true) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

int toInt(uint32_t v) {
  return static_cast<int>(v);
}

}  // namespace

void checkDds(dds_return_t rc, std::string_view what, std::string_view topic) {
  if (rc >= 0) return;
  std::string msg(what);
  if (!topic.empty()) msg += " on topic '" + std::string(topic) + "'";
  msg += ": ";
  msg += dds_strretcode(rc);
  throw DdsError(msg);
}

Entity::~Entity() {
  if (handle_ > 0) dds_delete(handle_);
}

Entity::Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

std::string IncompatibleQosStatus::policyName() const {
  switch (lastPolicy) {
    case DDS_DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case DDS_DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case DDS_PARTITION_QOS_POLICY_ID: return "PARTITION";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY";
    default: return "policy " + std::to_string(lastPolicy);
  }
}

TopicBase::TopicBase(const Participant& participant, const dds_topic_descriptor_t& descriptor,
                     std::string name)
    : name_(std::move(name)) {
  const dds_entity_t t =
      dds_create_topic(participant.handle(), &descriptor, name_.c_str(), nullptr, nullptr);
  checkDds(t, std::string("dds_create_topic (type ") + descriptor.m_typename + ")", name_);
  entity_ = Entity(t);
}

WriterBase::WriterBase(const Participant& participant, const TopicBase& topic,
                       const QosProfile& qos)
    : topic_(topic.name()) {
  const Qos q = Qos::writer(qos);
  const dds_entity_t w = dds_create_writer(participant.handle(), topic.handle(), q.get(), nullptr);
  checkDds(w, "dds_create_writer", topic_);
  entity_ = Entity(w);
}

MatchedStatus WriterBase::matched() const {
  dds_publication_matched_status_t s{};
  checkDds(dds_get_publication_matched_status(handle(), &s), "publication matched status", topic_);
  return MatchedStatus{toInt(s.current_count), toInt(s.total_count), s.current_count_change,
                       s.last_subscription_handle};
}

DeadlineStatus WriterBase::deadlineMissed() const {
  dds_offered_deadline_missed_status_t s{};
  checkDds(dds_get_offered_deadline_missed_status(handle(), &s), "offered deadline status", topic_);
  return DeadlineStatus{toInt(s.total_count), s.total_count_change};
}

IncompatibleQosStatus WriterBase::incompatibleQos() const {
  dds_offered_incompatible_qos_status_t s{};
  checkDds(dds_get_offered_incompatible_qos_status(handle(), &s), "offered incompatible QoS status",
           topic_);
  return IncompatibleQosStatus{toInt(s.total_count), s.total_count_change,
                               static_cast<int>(s.last_policy_id)};
}

bool WriterBase::waitForReaders(int count, double timeoutSeconds) const {
  return pollUntil(timeoutSeconds, [&] {
    dds_publication_matched_status_t s{};
    if (dds_get_publication_matched_status(handle(), &s) < 0) return false;
    return toInt(s.current_count) >= count;
  });
}

void WriterBase::assertLiveliness() const {
  checkDds(dds_assert_liveliness(handle()), "dds_assert_liveliness", topic_);
}

void WriterBase::writeRaw(const void* sample) const {
  checkDds(dds_write(handle(), sample), "dds_write", topic_);
}

void WriterBase::writeRawAt(const void* sample, dds_time_t sourceTimestamp) const {
  checkDds(dds_write_ts(handle(), sample, sourceTimestamp), "dds_write_ts", topic_);
}

bool WriterBase::tryWriteRaw(const void* sample) const noexcept {
  return dds_write(handle(), sample) >= 0;
}

ReaderBase::ReaderBase(const Participant& participant, const TopicBase& topic,
                       const QosProfile& qos)
    : topic_(topic.name()) {
  const Qos q = Qos::reader(qos);
  const dds_entity_t r = dds_create_reader(participant.handle(), topic.handle(), q.get(), nullptr);
  checkDds(r, "dds_create_reader", topic_);
  entity_ = Entity(r);
  const dds_entity_t c = dds_create_readcondition(r, DDS_ANY_STATE);
  checkDds(c, "dds_create_readcondition", topic_);
  condition_ = Entity(c);
  // No status triggers by default: a reader attached to a wait set wakes it for data only.
  checkDds(dds_set_status_mask(r, 0), "dds_set_status_mask", topic_);
}

void ReaderBase::enableStatusEvents() const {
  checkDds(dds_set_status_mask(handle(), DDS_SUBSCRIPTION_MATCHED_STATUS |
                                             DDS_LIVELINESS_CHANGED_STATUS |
                                             DDS_REQUESTED_DEADLINE_MISSED_STATUS |
                                             DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS),
           "dds_set_status_mask", topic_);
}

MatchedStatus ReaderBase::matched() const {
  dds_subscription_matched_status_t s{};
  checkDds(dds_get_subscription_matched_status(handle(), &s), "subscription matched status",
           topic_);
  return MatchedStatus{toInt(s.current_count), toInt(s.total_count), s.current_count_change,
                       s.last_publication_handle};
}

LivelinessStatus ReaderBase::liveliness() const {
  dds_liveliness_changed_status_t s{};
  checkDds(dds_get_liveliness_changed_status(handle(), &s), "liveliness changed status", topic_);
  return LivelinessStatus{toInt(s.alive_count), toInt(s.not_alive_count), s.alive_count_change,
                          s.not_alive_count_change, s.last_publication_handle};
}

DeadlineStatus ReaderBase::deadlineMissed() const {
  dds_requested_deadline_missed_status_t s{};
  checkDds(dds_get_requested_deadline_missed_status(handle(), &s), "requested deadline status",
           topic_);
  return DeadlineStatus{toInt(s.total_count), s.total_count_change};
}

IncompatibleQosStatus ReaderBase::incompatibleQos() const {
  dds_requested_incompatible_qos_status_t s{};
  checkDds(dds_get_requested_incompatible_qos_status(handle(), &s),
           "requested incompatible QoS status", topic_);
  return IncompatibleQosStatus{toInt(s.total_count), s.total_count_change,
                               static_cast<int>(s.last_policy_id)};
}

bool ReaderBase::waitForWriters(int count, double timeoutSeconds) const {
  return pollUntil(timeoutSeconds, [&] {
    dds_subscription_matched_status_t s{};
    if (dds_get_subscription_matched_status(handle(), &s) < 0) return false;
    return toInt(s.current_count) >= count;
  });
}

}  // namespace vsr::transport
