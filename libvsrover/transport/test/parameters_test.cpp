// SPDX-License-Identifier: GPL-2.0-or-later
// Parameter sets over DDS: accepted, refused with the reason, latched for late joiners.
#include "vsrover/transport/parameters.h"

#include <thread>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/transport/drive.h"
#include "vsrover_test/hostile_yaml.h"

namespace vsr::transport {
namespace {

using test::testDomainOptions;
using test::testNamespace;

// A parameter server for one node, served by its own thread the way a device process serves it,
// and the participant a tool uses to set parameters.
class ServedParameters {
 public:
  ServedParameters(std::string_view node, ParameterServer::Apply apply,
                   const std::string& initialYaml, EventHandler events = {})
      : server_(node_, testNamespace(), node, std::move(apply), initialYaml, std::move(events)),
        runner_(
            node_, [this](WaitSet& ws) { ws.attach(server_.dataCondition()); },
            [this] {
              server_.process();
              return 0.05;
            }),
        client_(tool_, testNamespace(), node) {}

  ParameterClient& client() { return client_; }
  const ParameterServer& server() const { return server_; }
  /// Stops serving; the options the apply function wrote may be read after this.
  void halt() { runner_.halt(); }

 private:
  Participant node_{testDomainOptions()};
  Participant tool_{testDomainOptions()};
  ParameterServer server_;
  test::Runner runner_;
  ParameterClient client_;
};

// The drive's runtime parameters: a set is applied to a copy so a refused set changes nothing.
ParameterServer::Apply applyDriveParameters(DriveServerOptions& options) {
  return [&options](const config::Node& root) {
    DriveServerOptions next = options;
    readDriveRuntimeParameters(root, next);
    options = next;
    return toYaml(options);
  };
}

TEST(Parameters, AcceptRefuseAndReport) {
  DriveServerOptions options;
  ServedParameters served("drive", applyDriveParameters(options), toYaml(options));
  ParameterClient& client = served.client();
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
  served.halt();
  EXPECT_DOUBLE_EQ(options.maxSpeed, 0.05);

  // A node that starts later gets the latest set (transient-local) from the tool's writer.
  Participant late(testDomainOptions());
  DriveServerOptions lateOptions;
  ParameterServer lateServer(
      late, testNamespace(), "drive",
      [&](const config::Node& root) {
        readDriveRuntimeParameters(root, lateOptions);
        return toYaml(lateOptions);
      },
      toYaml(lateOptions));
  ASSERT_TRUE(test::eventually(
      [&] {
        lateServer.process();
        return lateServer.last().revision == 5U;
      },
      5.0));
  EXPECT_FALSE(lateServer.last().accepted);  // revision 5 was the broken YAML
}

// No message ends a process: every hostile text is refused with a reason and counted, the
// parameters in force stay, and the server goes on to accept a valid set afterwards.
TEST(Parameters, HostileSetsAreRefusedAndTheServerKeepsServing) {
  DriveServerOptions options;
  ServedParameters served("drive", applyDriveParameters(options), toYaml(options));
  ParameterClient& client = served.client();
  std::uint64_t hostile = 0;
  for (const vsr::test::HostileText& h : vsr::test::hostileParameterTexts()) {
    SCOPED_TRACE(h.name);
    const auto a = client.set(h.text, 10.0);
    ASSERT_TRUE(a) << "no answer to the " << h.name;
    EXPECT_FALSE(a->accepted);
    EXPECT_FALSE(a->message.empty());
    EXPECT_LT(a->message.size(), 1000U) << a->message.substr(0, 300);  // an excerpt, not the text
    EXPECT_EQ(a->message.find("bad conversion"), std::string::npos) << a->message;
    EXPECT_NE(a->effectiveYaml.find("max_speed: 0.09"), std::string::npos);  // unchanged
    ++hostile;
  }
  const auto keyAnswer = client.set("{[a, b]: 1}", 5.0);
  ASSERT_TRUE(keyAnswer);
  EXPECT_NE(keyAnswer->message.find("a key that is not a name (a list at line 1, column 2)"),
            std::string::npos)
      << keyAnswer->message;
  ++hostile;
  const auto good = client.set("max_speed: 0.05\n", 5.0);
  ASSERT_TRUE(good);
  EXPECT_TRUE(good->accepted) << good->message;
  EXPECT_NE(good->effectiveYaml.find("max_speed: 0.05"), std::string::npos);
  served.halt();
  EXPECT_DOUBLE_EQ(options.maxSpeed, 0.05);
  EXPECT_EQ(served.server().refused(), hostile);
  EXPECT_EQ(served.server().accepted(), 1U);
}

// The last resort: whatever Apply throws (not only vsr::Exception) refuses the set.
TEST(Parameters, AnyExceptionOfApplyRefusesTheSet) {
  int calls = 0;
  test::Events events;
  ServedParameters served(
      "camera",
      [&](const config::Node& root) -> std::string {
        ++calls;
        if (root.has("yaml")) (void)root.child("yaml").yaml().as<std::vector<int>>();  // yaml-cpp
        if (root.has("std")) throw std::out_of_range("index 7 out of range");
        if (root.has("other")) throw 42;  // not even a std::exception
        return "ok: true\n";
      },
      "ok: true\n", events.handler());
  ParameterClient& client = served.client();
  const auto yaml = client.set("yaml: 3\n", 5.0);
  ASSERT_TRUE(yaml);
  EXPECT_FALSE(yaml->accepted);
  EXPECT_NE(yaml->message.find("could not be applied: bad conversion (line 1, column 7)"),
            std::string::npos)
      << yaml->message;
  const auto stdError = client.set("std: 1\n", 5.0);
  ASSERT_TRUE(stdError);
  EXPECT_FALSE(stdError->accepted);
  EXPECT_NE(stdError->message.find("could not be applied: index 7 out of range"), std::string::npos)
      << stdError->message;
  const auto other = client.set("other: 1\n", 5.0);
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->accepted);
  EXPECT_NE(other->message.find("an exception of unknown type"), std::string::npos)
      << other->message;
  const auto ok = client.set("fine: 1\n", 5.0);
  ASSERT_TRUE(ok);
  EXPECT_TRUE(ok->accepted);
  served.halt();
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(served.server().refused(), 3U);
  EXPECT_EQ(served.server().accepted(), 1U);
  EXPECT_TRUE(events.contains("(3 refused so far)")) << events.all();
}

}  // namespace
}  // namespace vsr::transport
