// SPDX-License-Identifier: GPL-2.0-or-later
// Participant, loopback configuration, QoS on the wire-relevant side, typed entities and errors.
#include "vsrover/transport/participant.h"

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "test_domain.h"

#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/topics.h"
#include "vsrover/transport/waitset.h"

namespace vsr::transport {
namespace {

using test::testDomainOptions;
using test::testNamespace;

// Restores an environment variable at scope exit.
class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
  }
  ~EnvGuard() {
    if (old_.empty()) {
      ::unsetenv(name_);
    } else {
      ::setenv(name_, old_.c_str(), 1);
    }
  }

 private:
  const char* name_;
  std::string old_;
};

TEST(LoopbackConfig, IsLoopbackOnly) {
  const std::string& xml = loopbackConfig();
  EXPECT_NE(xml.find("<Domain Id=\"any\">"), std::string::npos);
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
  const std::string tag = "<MaxAutoParticipantIndex>";
  const auto at = xml.find(tag);
  ASSERT_NE(at, std::string::npos);
  EXPECT_GE(std::stoi(xml.substr(at + tag.size())), 20);
  // Exactly one peer, and it is the loopback address.
  int peers = 0;
  for (auto p = xml.find("<Peer "); p != std::string::npos; p = xml.find("<Peer ", p + 1)) {
    ++peers;
    const std::string expected = "<Peer address=\"127.0.0.1\"/>";
    EXPECT_EQ(xml.substr(p, expected.size()), expected);
  }
  EXPECT_EQ(peers, 1);
}

TEST(Participant, JoinsTheLoopbackDomainAndSharesIt) {
  const DomainOptions o = testDomainOptions();
  Participant a(o);
  Participant b(o);
  EXPECT_GT(a.handle(), 0);
  EXPECT_GT(b.handle(), 0);
  EXPECT_EQ(a.domainId(), o.domainId);
  Participant moved(std::move(a));
  EXPECT_GT(moved.handle(), 0);
  EXPECT_EQ(
      configurationSummary(),
      std::string(
          "built-in loopback configuration (interface lo, unicast peer 127.0.0.1, no multicast)"));
}

TEST(Participant, RefusesAnotherConfigurationForTheSameDomain) {
  const DomainOptions o = testDomainOptions();
  Participant a(o);
  DomainOptions other = o;
  other.config = loopbackConfig() + "<!-- different -->";
  try {
    Participant b(other);
    FAIL() << "a second configuration for one domain was accepted";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("another configuration"), std::string::npos) << e.what();
  }
}

TEST(Participant, ReportsAMissingCycloneUriFile) {
  EnvGuard guard("CYCLONEDDS_URI");
  ::setenv("CYCLONEDDS_URI", "file:///nonexistent/vsr-cyclone.xml", 1);
  DomainOptions o;
  o.domainId = test::testDomain();
  try {
    Participant p(o);
    FAIL() << "a missing CYCLONEDDS_URI file was accepted";
  } catch (const DdsError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/vsr-cyclone.xml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
    EXPECT_NE(msg.find("CYCLONEDDS_URI"), std::string::npos) << msg;
  }
  EXPECT_NE(configurationSummary().find("CYCLONEDDS_URI=file:///nonexistent"), std::string::npos);
}

TEST(Participant, UsesAnExistingCycloneUriFile) {
  EnvGuard guard("CYCLONEDDS_URI");
  const std::string file =
      std::string(VSR_TRANSPORT_SOURCE_DIR) + "/config/cyclonedds-loopback.xml";
  ::setenv("CYCLONEDDS_URI", ("file://" + file).c_str(), 1);
  DomainOptions o;
  o.domainId = test::testDomain();
  Participant p(o);
  EXPECT_GT(p.handle(), 0);
}

TEST(DomainOptions, ValidatesIdsAndRosDomainId) {
  DomainOptions o;
  o.domainId = 233;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.domainId = -2;
  EXPECT_THROW(o.validate(), InvalidArgument);
  EnvGuard guard("ROS_DOMAIN_ID");
  o.domainId = -1;
  ::setenv("ROS_DOMAIN_ID", "17", 1);
  EXPECT_EQ(o.resolvedDomainId(), 17);
  ::setenv("ROS_DOMAIN_ID", "seventeen", 1);
  EXPECT_THROW((void)o.resolvedDomainId(), InvalidArgument);
  ::setenv("ROS_DOMAIN_ID", "300", 1);
  EXPECT_THROW((void)o.resolvedDomainId(), InvalidArgument);
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(o.resolvedDomainId(), 0);
}

TEST(Entities, TwistRoundTripWithRosTypeNameXcdr1AndNoAutodispose) {
  Participant p(testDomainOptions());
  const std::string name = topicName(testNamespace(), topic::kCmdVel);
  Topic<TwistMsg> topic(p, name);
  char typeName[128] = {};
  ASSERT_GT(dds_get_type_name(topic.handle(), typeName, sizeof typeName), 0);
  EXPECT_STREQ(typeName, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(name, "rt/" + testNamespace() + "/cmd_vel");

  Writer<TwistMsg> writer(p, topic, commandWriterQos(0.3));
  Reader<TwistMsg> reader(p, topic, commandReaderQos(0.3, true));
  // The writer's QoS as Cyclone holds it.
  dds_qos_t* q = dds_create_qos();
  ASSERT_EQ(dds_get_qos(writer.handle(), q), DDS_RETCODE_OK);
  uint32_t n = 0;
  dds_data_representation_id_t* ids = nullptr;
  ASSERT_TRUE(dds_qget_data_representation(q, &n, &ids));
  ASSERT_EQ(n, 1U);
  EXPECT_EQ(ids[0], DDS_DATA_REPRESENTATION_XCDR1);
  dds_free(ids);
  bool autodispose = true;
  ASSERT_TRUE(dds_qget_writer_data_lifecycle(q, &autodispose));
  EXPECT_FALSE(autodispose);
  dds_liveliness_kind_t kind{};
  dds_duration_t lease = 0;
  ASSERT_TRUE(dds_qget_liveliness(q, &kind, &lease));
  EXPECT_EQ(kind, DDS_LIVELINESS_MANUAL_BY_TOPIC);
  EXPECT_EQ(lease, DDS_MSECS(300));
  dds_duration_t deadline = 0;
  ASSERT_TRUE(dds_qget_deadline(q, &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(300));
  dds_delete_qos(q);

  ASSERT_TRUE(writer.waitForReaders(1, 5.0));
  TwistMsg t{};
  t.linear.x = 0.05;
  t.angular.z = -0.1;
  const dds_time_t stamp = dds_time() - DDS_MSECS(5);
  writer.writeAt(t, stamp);
  WaitSet ws(p);
  ws.attach(reader.dataCondition());
  int got = 0;
  for (int i = 0; i < 100 && got == 0; ++i) {
    ws.wait(0.05);
    got += reader.take([&](const TwistMsg& r, const SampleMeta& meta) {
      EXPECT_DOUBLE_EQ(r.linear.x, 0.05);
      EXPECT_DOUBLE_EQ(r.angular.z, -0.1);
      EXPECT_EQ(meta.sourceTimestamp, stamp);
      EXPECT_NE(meta.publication, 0U);
    });
  }
  EXPECT_EQ(got, 1);
}

TEST(Entities, ErrorsNameTheTopic) {
  Participant p(testDomainOptions());
  const std::string name = "rt/" + testNamespace() + "/bad*name";
  try {
    Topic<TwistMsg> bad(p, name);
    FAIL() << "the topic name '" << name << "' was accepted";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("geometry_msgs::msg::dds_::Twist_"), std::string::npos)
        << e.what();
  }
}

TEST(Entities, ReaderRequestingADeadlineRefusesAWriterOfferingNone) {
  Participant p(testDomainOptions());
  Topic<TwistMsg> topic(p, topicName(testNamespace(), "deadline"));
  Reader<TwistMsg> reader(p, topic, commandReaderQos(0.3, true));
  QosProfile none;  // reliable, volatile, keep-last 1, no deadline: a ROS 2 default publisher
  Writer<TwistMsg> plain(p, topic, none);
  EXPECT_FALSE(plain.waitForReaders(1, 1.0));
  const IncompatibleQosStatus q = reader.incompatibleQos();
  EXPECT_GE(q.total, 1);
  EXPECT_EQ(q.policyName(), "DEADLINE");
  // Without the requirement the same writer matches.
  Reader<TwistMsg> lenient(p, topic, commandReaderQos(0.3, false));
  EXPECT_TRUE(plain.waitForReaders(1, 5.0));
}

TEST(Qos, ProfilesValidateAndDescribe) {
  EXPECT_EQ(
      commandWriterQos(0.3).describe(),
      "reliable, volatile, keep-last 1, deadline 0.300 s, liveliness manual-by-topic 0.300 s");
  EXPECT_EQ(sensorQos().describe(), "best-effort, volatile, keep-last 1");
  EXPECT_EQ(latchedQos().describe(), "reliable, transient-local, keep-last 1");
  EXPECT_EQ(commandReaderQos(0.3, false).describe(), "reliable, volatile, keep-last 1");
  EXPECT_EQ(stateQos(500).describe(), "reliable, volatile, keep-last 500");
  EXPECT_THROW((void)stateQos(0), InvalidArgument);
  QosProfile bad;
  bad.depth = 0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad.depth = 1;
  bad.deadline = -1.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

TEST(Topics, NamesFollowRos2) {
  EXPECT_EQ(topicName("", topic::kCmdVel), "rt/cmd_vel");
  EXPECT_EQ(topicName("rover", topic::kLeftImage), "rt/rover/camera/left/image_raw");
  EXPECT_EQ(topicName("a/b_2", topic::kHeadStatus), "rt/a/b_2/head/status");
  EXPECT_EQ(parametersTopic("", "drive"), "rt/vsrover/drive/parameters");
  for (const char* bad : {"/rover", "rover/", "a//b", "2rover", "ro ver", "a/1b"}) {
    EXPECT_THROW((void)topicName(bad, "cmd_vel"), InvalidArgument) << bad;
  }
}

}  // namespace
}  // namespace vsr::transport
