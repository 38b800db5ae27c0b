// SPDX-License-Identifier: GPL-2.0-or-later
// The sequence topics: uploads reach the program's callback and are answered (accepted, or
// refused with the reason), panorama frames arrive in order with their labels and pixels, the
// report is latched for a console that joins late.
#include "vsrover/transport/sequence_channel.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/core/error.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {
namespace {

using test::testDomainOptions;
using test::testNamespace;

TEST(SequenceChannel, UploadsReachTheCallbackAndAreAnswered) {
  Participant rover(testDomainOptions());
  Participant console(testDomainOptions());
  std::vector<int> started;
  SequenceChannel channel(
      rover, testNamespace(),
      [&](const config::Node& root) {
        const int id = root.child("id").as<int>();
        if (id == 13) throw InvalidArgument("sequence 13 refused: unlucky");
        started.push_back(id);
        return "running: sequence " + std::to_string(id) + "\n";
      },
      "running: idle\n");
  ParameterClient client(console, testNamespace(), kSequenceNode);
  const auto initial = client.latest(5.0);
  ASSERT_TRUE(initial);
  EXPECT_TRUE(initial->accepted);
  EXPECT_EQ(initial->effectiveYaml, "running: idle\n");

  {
    test::Runner runner(
        rover, [&](WaitSet& ws) { ws.attach(channel.dataCondition()); },
        [&] {
          channel.process();
          return 0.05;
        });
    const auto a = client.set("id: 7\nsteps: [{report: {}}]\n", 5.0);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->accepted) << a->message;
    EXPECT_EQ(a->effectiveYaml, "running: sequence 7\n");
    const auto b = client.set("id: 13\n", 5.0);
    ASSERT_TRUE(b);
    EXPECT_FALSE(b->accepted);
    EXPECT_NE(b->message.find("unlucky"), std::string::npos) << b->message;
  }
  EXPECT_EQ(started, std::vector<int>{7});
}

TEST(SequenceChannel, PublishesFramesInOrderAndLatchesTheReport) {
  Participant rover(testDomainOptions());
  Participant console(testDomainOptions());
  SequenceChannel channel(
      rover, testNamespace(), [](const config::Node&) { return std::string("running\n"); },
      "running: idle\n");
  Topic<ImageMsg> panoramaTopic(console, topicName(testNamespace(), topic::kSequencePanorama));
  Reader<ImageMsg> panorama(console, panoramaTopic, stateQos(36));
  // The channel's writer may match the reader a moment after the reader matched it (volatile:
  // frames written before are lost to it): probe until one arrives. Later probes still under
  // way arrive before the frames (one reliable writer keeps its order) and are skipped below.
  const GrayImage probe(1, 1);
  ASSERT_TRUE(test::eventually(
      [&] {
        channel.publishFrame(probe, 1.0, "probe");
        return panorama.take([](const ImageMsg&, const SampleMeta&) {}) > 0;
      },
      5.0));

  for (int i = 0; i < 3; ++i) {
    GrayImage image(4, 3, static_cast<std::uint8_t>(10 * (i + 1)));
    image(3, 2) = 200;
    channel.publishFrame(image, 20.0 + i, "sequence 7 image " + std::to_string(i + 1) + "/3");
  }
  std::vector<std::string> labels;
  std::vector<double> stamps;
  std::vector<GrayImage> images;
  ASSERT_TRUE(test::eventually(
      [&] {
        panorama.take([&](const ImageMsg& m, const SampleMeta&) {
          if (toString(m.header.frame_id) == "probe") return;
          labels.push_back(toString(m.header.frame_id));
          stamps.push_back(toSeconds(m.header.stamp));
          images.emplace_back();
          EXPECT_EQ(copyImage(m, images.back()), "");
        });
        return labels.size() >= 3;
      },
      5.0));
  ASSERT_EQ(labels.size(), 3U);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(labels[i], "sequence 7 image " + std::to_string(i + 1) + "/3");
    EXPECT_DOUBLE_EQ(stamps[i], 20.0 + i);
    ASSERT_EQ(images[i].width(), 4);
    ASSERT_EQ(images[i].height(), 3);
    EXPECT_EQ(images[i](0, 0), 10 * (i + 1));
    EXPECT_EQ(images[i](3, 2), 200);
  }

  channel.publishReport("sequence: 7\noutcome: arrived\n", 31.5);
  channel.publishReport("sequence: 8\noutcome: refused\n", 42.25);
  // A console that joins now gets the latest report at once.
  Topic<ParametersMsg> reportTopic(console, topicName(testNamespace(), topic::kSequenceReport));
  Reader<ParametersMsg> reports(console, reportTopic, latchedQos());
  std::vector<std::string> yaml;
  std::uint32_t revision = 0;
  double stamp = 0.0;
  ASSERT_TRUE(test::eventually(
      [&] {
        reports.take([&](const ParametersMsg& m, const SampleMeta&) {
          yaml.push_back(toString(m.yaml));
          revision = m.revision;
          stamp = toSeconds(m.header.stamp);
        });
        return !yaml.empty();
      },
      5.0));
  ASSERT_EQ(yaml.size(), 1U);
  EXPECT_EQ(yaml[0], "sequence: 8\noutcome: refused\n");
  EXPECT_EQ(revision, 2U);
  EXPECT_DOUBLE_EQ(stamp, 42.25);
}

}  // namespace
}  // namespace vsr::transport
