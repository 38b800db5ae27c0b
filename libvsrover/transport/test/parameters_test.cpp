// SPDX-License-Identifier: GPL-2.0-or-later
// Parameter sets over DDS: accepted, refused with the reason, latched for late joiners.
#include <gtest/gtest.h>

#include <thread>

#include "runner.h"
#include "test_domain.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/parameters.h"

namespace vsr::transport {
namespace {

using test::testDomainOptions;
using test::testNamespace;

TEST(Parameters, AcceptRefuseAndReport) {
  Participant node(testDomainOptions());
  Participant tool(testDomainOptions());
  DriveServerOptions options;
  ParameterServer server(node, testNamespace(), "drive", [&](const config::Node& root) {
    DriveServerOptions next = options;
    readDriveRuntimeParameters(root, next);
    options = next;
    return toYaml(options);
  }, toYaml(options));
  test::Runner runner(node, [&](WaitSet& ws) { ws.attach(server.dataCondition()); },
                      [&] { server.process(); return 0.05; });
  ParameterClient client(tool, testNamespace(), "drive");
  const auto initial = client.latest(5.0);
  ASSERT_TRUE(initial);
  EXPECT_EQ(initial->revision, 0U);
  EXPECT_TRUE(initial->accepted);
  EXPECT_NE(initial->effectiveYaml.find("max_speed: 0.09"), std::string::npos);

  auto a = client.set("max_speed: 0.05\n", 5.0);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->accepted) << a->message;
  EXPECT_EQ(a->revision, 1U);
  EXPECT_NE(a->effectiveYaml.find("max_speed: 0.05"), std::string::npos);

  auto b = client.set("max_sped: 0.05\n", 5.0);
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->accepted);
  EXPECT_EQ(b->revision, 2U);
  EXPECT_NE(b->message.find("max_sped"), std::string::npos) << b->message;
  EXPECT_NE(b->effectiveYaml.find("max_speed: 0.05"), std::string::npos);  // unchanged

  auto c = client.set("max_speed: 20\n", 5.0);
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->accepted);
  EXPECT_NE(c->message.find("max_speed = 20 is outside 0 .. 10"), std::string::npos) << c->message;
  auto d = client.set("command_timeout: 1\n", 5.0);
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->accepted);
  EXPECT_NE(d->message.find("cannot change while vsr-drive runs"), std::string::npos) << d->message;
  auto e = client.set("max_speed: [1, 2\n", 5.0);  // not YAML
  ASSERT_TRUE(e);
  EXPECT_FALSE(e->accepted);
  runner.halt();
  EXPECT_DOUBLE_EQ(options.maxSpeed, 0.05);

  // A node that starts later gets the latest set (transient-local) from the tool's writer.
  Participant late(testDomainOptions());
  DriveServerOptions lateOptions;
  ParameterServer lateServer(late, testNamespace(), "drive", [&](const config::Node& root) {
    readDriveRuntimeParameters(root, lateOptions);
    return toYaml(lateOptions);
  }, toYaml(lateOptions));
  ASSERT_TRUE(test::eventually([&] { lateServer.process(); return lateServer.last().revision == 5U; }, 5.0));
  EXPECT_FALSE(lateServer.last().accepted);  // revision 5 was the broken YAML
}

}  // namespace
}  // namespace vsr::transport
