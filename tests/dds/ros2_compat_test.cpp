// SPDX-License-Identifier: GPL-2.0-or-later
// ROS 2 wire compatibility: a plain DDS program, written only against Cyclone's C API and the
// generated types, with the ROS 2 topic and type names (what rmw_cyclonedds uses), drives
// vsr-drive with geometry_msgs/Twist on rt/cmd_vel and reads sensor_msgs/JointState from
// vsr-pantilt on rt/head/joint_states. Both sides are configured as a ROS 2 system would be:
// CYCLONEDDS_URI pointing at the shipped loopback configuration.
//
// Nothing from vsrover's DDS wrappers is used on the DDS side here; vsrover's process helper
// only starts and ends the programs.
#include <chrono>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <unistd.h>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <gtest/gtest.h>

#include "vsrover/dds/geometry_msgs.h"
#include "vsrover/dds/sensor_msgs.h"
#include "vsrover/dds/vsrover_msgs.h"
#include "vsrover/transport/process.h"

namespace {

using Clock = std::chrono::steady_clock;

int domainId() {
  static const int id = [] {
    std::random_device rd;
    return 1 + static_cast<int>(rd() % 230U);
  }();
  return id;
}

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// What a ROS 2 node does: CYCLONEDDS_URI, and a participant in ROS_DOMAIN_ID.
class Ros2Side : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("CYCLONEDDS_URI", "file://" VSR_LOOPBACK_XML, 1);
    participant_ =
        dds_create_participant(static_cast<dds_domainid_t>(domainId()), nullptr, nullptr);
    ASSERT_GT(participant_, 0) << dds_strretcode(participant_);
  }
  void TearDown() override {
    if (participant_ > 0) dds_delete(participant_);
  }
  vsr::transport::Subprocess start(const char* program, std::vector<std::string> args) {
    args.push_back("--domain");
    args.push_back(std::to_string(domainId()));
    vsr::transport::SpawnOptions o;
    o.args = args;
    o.env = {{"CYCLONEDDS_URI", "file://" VSR_LOOPBACK_XML}};
    return vsr::transport::Subprocess::spawn(program, o);
  }
  // rmw_cyclonedds's writer QoS: reliable, volatile, keep-last depth, XCDR1, no autodispose.
  static dds_qos_t* rosWriterQos(int depth, dds_duration_t deadline) {
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
    dds_qset_deadline(q, deadline);
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(q, 1, &xcdr1);
    dds_qset_writer_data_lifecycle(q, false);
    return q;
  }
  static dds_qos_t* rosReaderQos() {
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
    return q;
  }
  static bool waitMatched(dds_entity_t writer, double timeout) {
    const auto start = Clock::now();
    while (since(start) < timeout) {
      dds_publication_matched_status_t s{};
      dds_get_publication_matched_status(writer, &s);
      if (s.current_count > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  // Publishes a Twist at 10 Hz for \p seconds; returns the latest DriveState's commanded_v.
  double driveFor(dds_entity_t writer, dds_entity_t stateReader, double v, double seconds,
                  vsrover_msgs_msg_dds__DriveState_* last) {
    const auto start = Clock::now();
    double commanded = -1.0;
    while (since(start) < seconds) {
      geometry_msgs_msg_dds__Twist_ t{};
      t.linear.x = v;
      EXPECT_EQ(dds_write(writer, &t), DDS_RETCODE_OK);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      void* samples[8] = {};
      dds_sample_info_t infos[8];
      const dds_return_t n = dds_take(stateReader, samples, infos, 8, 8);
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* s = static_cast<const vsrover_msgs_msg_dds__DriveState_*>(samples[i]);
        commanded = s->commanded_v;
        if (last != nullptr) {
          last->commanded_v = s->commanded_v;
          last->stopped = s->stopped;
          last->commands_accepted = s->commands_accepted;
          last->v = s->v;
        }
      }
      if (n > 0) dds_return_loan(stateReader, samples, n);
    }
    return commanded;
  }
  dds_entity_t participant_ = 0;
};

TEST_F(Ros2Side, TwistDrivesVsrDriveAndJointStatesComeFromVsrPantilt) {
  auto drive = start(VSR_DRIVE_EXE, {});
  auto head = start(VSR_PANTILT_EXE, {});

  const dds_entity_t cmdTopic = dds_create_topic(participant_, &geometry_msgs_msg_dds__Twist__desc,
                                                 "rt/cmd_vel", nullptr, nullptr);
  ASSERT_GT(cmdTopic, 0);
  char typeName[128];
  ASSERT_GT(dds_get_type_name(cmdTopic, typeName, sizeof typeName), 0);
  EXPECT_STREQ(typeName, "geometry_msgs::msg::dds_::Twist_");
  // A ROS 2 publisher that offers a deadline (rclcpp::QoS(10).deadline(200ms)).
  dds_qos_t* wq = rosWriterQos(10, DDS_MSECS(200));
  const dds_entity_t writer = dds_create_writer(participant_, cmdTopic, wq, nullptr);
  dds_delete_qos(wq);
  ASSERT_GT(writer, 0);
  ASSERT_TRUE(waitMatched(writer, 10.0)) << "vsr-drive's reader did not match";

  const dds_entity_t stateTopic = dds_create_topic(
      participant_, &vsrover_msgs_msg_dds__DriveState__desc, "rt/drive/state", nullptr, nullptr);
  dds_qos_t* rq = rosReaderQos();
  const dds_entity_t stateReader = dds_create_reader(participant_, stateTopic, rq, nullptr);
  ASSERT_GT(stateReader, 0);
  vsrover_msgs_msg_dds__DriveState_ last{};
  EXPECT_DOUBLE_EQ(driveFor(writer, stateReader, 0.05, 1.0, &last), 0.05);
  EXPECT_FALSE(last.stopped);
  EXPECT_GT(last.v, 0.0);
  EXPECT_GE(last.commands_accepted, 5U);

  // sensor_msgs/JointState from vsr-pantilt, with a default ROS 2 subscription.
  const dds_entity_t jsTopic =
      dds_create_topic(participant_, &sensor_msgs_msg_dds__JointState__desc, "rt/head/joint_states",
                       nullptr, nullptr);
  const dds_entity_t jsReader = dds_create_reader(participant_, jsTopic, rq, nullptr);
  dds_delete_qos(rq);
  ASSERT_GT(jsReader, 0);
  bool got = false;
  const auto start0 = Clock::now();
  while (!got && since(start0) < 10.0) {
    void* samples[4] = {};
    dds_sample_info_t infos[4];
    const dds_return_t n = dds_take(jsReader, samples, infos, 4, 4);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* js = static_cast<const sensor_msgs_msg_dds__JointState_*>(samples[i]);
      ASSERT_EQ(js->name._length, 2U);
      EXPECT_STREQ(js->name._buffer[0], "pan");
      EXPECT_STREQ(js->name._buffer[1], "tilt");
      EXPECT_EQ(js->position._length, 2U);
      EXPECT_EQ(js->velocity._length, 2U);
      EXPECT_GT(js->header.stamp.sec, 1600000000);
      got = true;
    }
    if (n > 0) dds_return_loan(jsReader, samples, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(got) << "no JointState on rt/head/joint_states";

  // On the wire: XCDR1 (encapsulation CDR_LE = 0x0001), as rmw_cyclonedds expects.
  struct ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  bool checked = false;
  const auto start1 = Clock::now();
  while (!checked && since(start1) < 5.0) {
    if (dds_takecdr(jsReader, &sd, 1, &info, DDS_ANY_STATE) == 1) {
      unsigned char header[4] = {};
      ddsi_serdata_to_ser(sd, 0, 4, header);
      EXPECT_EQ(header[0], 0x00);
      EXPECT_EQ(header[1], 0x01) << "encapsulation " << int(header[0]) << "," << int(header[1]);
      ddsi_serdata_unref(sd);
      checked = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(checked);

  // The drive stops when the ROS 2 side stops commanding.
  bool stopped = false;
  const auto start2 = Clock::now();
  while (!stopped && since(start2) < 3.0) {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(stateReader, samples, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        stopped =
            stopped || static_cast<const vsrover_msgs_msg_dds__DriveState_*>(samples[i])->stopped;
      }
    }
    if (n > 0) dds_return_loan(stateReader, samples, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(stopped);
  dds_delete(writer);
  EXPECT_EQ(drive.terminate(), 0);
  EXPECT_EQ(head.terminate(), 0);
}

TEST_F(Ros2Side, ADefaultQosPublisherNeedsAcceptAnyWriter) {
  const dds_entity_t cmdTopic = dds_create_topic(participant_, &geometry_msgs_msg_dds__Twist__desc,
                                                 "rt/cmd_vel", nullptr, nullptr);
  // rclcpp's default publisher QoS: reliable, volatile, keep-last 10, no deadline.
  dds_qos_t* wq = rosWriterQos(10, DDS_INFINITY);
  const dds_entity_t writer = dds_create_writer(participant_, cmdTopic, wq, nullptr);
  dds_delete_qos(wq);
  ASSERT_GT(writer, 0);
  {
    auto strict = start(VSR_DRIVE_EXE, {});
    // The strict drive refuses it: incompatible QoS (deadline) on the writer's side too.
    const auto s0 = Clock::now();
    dds_offered_incompatible_qos_status_t inc{};
    while (since(s0) < 10.0) {
      dds_get_offered_incompatible_qos_status(writer, &inc);
      if (inc.total_count > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_GT(inc.total_count, 0U);
    EXPECT_EQ(inc.last_policy_id, DDS_DEADLINE_QOS_POLICY_ID);
    EXPECT_FALSE(waitMatched(writer, 0.5));
    EXPECT_EQ(strict.terminate(), 0);
  }
  auto lenient = start(VSR_DRIVE_EXE, {"--accept-any-writer"});
  ASSERT_TRUE(waitMatched(writer, 10.0));
  const dds_entity_t stateTopic = dds_create_topic(
      participant_, &vsrover_msgs_msg_dds__DriveState__desc, "rt/drive/state", nullptr, nullptr);
  dds_qos_t* rq = rosReaderQos();
  const dds_entity_t stateReader = dds_create_reader(participant_, stateTopic, rq, nullptr);
  dds_delete_qos(rq);
  EXPECT_DOUBLE_EQ(driveFor(writer, stateReader, 0.04, 1.0, nullptr), 0.04);
  EXPECT_EQ(lenient.terminate(), 0);
}

}  // namespace
