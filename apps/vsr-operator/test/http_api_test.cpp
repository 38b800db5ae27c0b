// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-operator's HTTP API as a careless or hostile client meets it: the test serves the API on
// 127.0.0.1 (a free port) onto a console in the DDS test domain, asks it with cpp-httplib's
// client and stops the server at the end. Bodies beyond the limit are 413 naming it (with and
// without a Content-Length) and the console keeps answering; malformed query values and bodies
// are 400 naming the parameter or field, with no exception names or library messages; absurd
// stamps are refused naming the field and showing the value; every command's answer carries
// its notice, and a refusal stays the newest notice.
#include "http_api.h"

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/console/console.h"
#include "vsrover/core/error.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"

namespace vsr::operatorapp {
namespace {

namespace con = vsr::console;
namespace tr = vsr::transport;
using nlohmann::json;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// What no response may carry: exception type names and library messages.
void expectNoInternals(const httplib::Response& r) {
  EXPECT_FALSE(r.has_header("EXCEPTION_WHAT")) << r.get_header_value("EXCEPTION_WHAT");
  for (const char* leak : {"std::", "exception", "stod", "stoul", "what()", "yaml-cpp",
                           "parse_error", "type_error", "invalid_argument", "out_of_range"}) {
    EXPECT_FALSE(has(r.body, leak)) << "'" << leak << "' in " << r.body;
  }
}

// The error message of a JSON error response.
std::string errorOf(const httplib::Response& r) {
  const json j = json::parse(r.body, nullptr, false);
  if (!j.is_object() || !j.contains("error") || !j["error"].is_string())
    return "(no error: " + r.body + ")";
  return j["error"].get<std::string>();
}

class OperatorHttp : public ::testing::Test {
 protected:
  OperatorHttp() : participant_(tr::test::testDomainOptions()), console_(participant_, options()) {}

  static con::ConsoleOptions options() {
    con::ConsoleOptions o;
    o.ns = tr::test::testNamespace() + "_http";
    return o;
  }
  // Serves the API with \p http on 127.0.0.1.
  void start(const HttpOptions& http = {}) {
    addApiRoutes(server_, console_, http);
    port_ = server_.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port_, 0);
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    ASSERT_TRUE(tr::test::eventually([this] { return server_.is_running(); }, 10.0));
  }
  void TearDown() override {
    server_.stop();
    if (thread_.joinable()) thread_.join();
  }
  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port_);
    c->set_read_timeout(60, 0);
    c->set_write_timeout(60, 0);
    return c;
  }
  httplib::Result get(const std::string& path) const { return client()->Get(path); }
  httplib::Result post(const std::string& path, const std::string& body) const {
    return client()->Post(path, body, "application/json");
  }
  json state() const {
    const httplib::Result r = get("/api/state");
    return r && r->status == 200 ? json::parse(r->body) : json();
  }

  tr::Participant participant_;
  con::Console console_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
};

TEST(OperatorHttpOptions, TheBodyLimitIsValidated) {
  EXPECT_NO_THROW(HttpOptions{}.validate());
  EXPECT_EQ(HttpOptions{}.maxBodyBytes, 65536U);
  try {
    HttpOptions{1023}.validate();
    ADD_FAILURE() << "1023 bytes accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_TRUE(has(e.what(), "--max-body-bytes 1023 is outside 1024 .. 16777216")) << e.what();
  }
  EXPECT_THROW(HttpOptions{16777217}.validate(), InvalidArgument);
  EXPECT_NO_THROW(HttpOptions{1024}.validate());
  httplib::Server server;
  tr::Participant p(tr::test::testDomainOptions());
  con::ConsoleOptions o;
  o.ns = tr::test::testNamespace() + "_opt";
  con::Console console(p, o);
  EXPECT_THROW(addApiRoutes(server, console, HttpOptions{0}), InvalidArgument);
}

TEST(OperatorHttpNumbers, OnlyWholeDigitsAreAnIndex) {
  EXPECT_EQ(parseIndex("0"), 0U);
  EXPECT_EQ(parseIndex("42"), 42U);
  for (const char* bad : {"", "-1", "+1", "1.5", "NaN", "99999999999999999999999", "0x1", " 1"}) {
    EXPECT_FALSE(parseIndex(bad)) << bad;
  }
}

TEST_F(OperatorHttp, BodiesBeyondTheLimitAre413NamingItAndTheConsoleKeepsAnswering) {
  start();
  // 50 MB of parameter set: refused unread (it once froze the console for 10 s while parsed).
  const std::string huge = R"({"yaml": ")" + std::string(50U << 20U, 'a') + R"("})";
  const httplib::Result r = post("/api/parameters", huge);
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 413);
  EXPECT_TRUE(has(errorOf(*r), "larger than the console's limit of 65536 bytes")) << r->body;
  EXPECT_FALSE(json::parse(r->body)["queued"].get<bool>());
  expectNoInternals(*r);
  // Nothing of it reached the console, and the console answers the page and an emergency stop.
  const json s = state();
  ASSERT_TRUE(s.is_object());
  EXPECT_TRUE(s["notices"]["parameters"].is_null());
  const httplib::Result e = post("/api/estop", "");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->status, 200) << e->body;
  EXPECT_TRUE(json::parse(e->body)["queued"].get<bool>());
}

TEST_F(OperatorHttp, TheLimitHoldsForChunkedBodiesAndABodyAtTheLimitPasses) {
  HttpOptions http;
  http.maxBodyBytes = 1024;
  start(http);
  // Without a Content-Length (chunked, 1 MiB): kept up to the limit, the rest read and dropped,
  // then refused.
  const std::string chunk(4096, ' ');
  const httplib::Result chunked = client()->Post(
      "/api/parameters",
      [&](std::size_t offset, httplib::DataSink& sink) {
        if (offset >= 256 * chunk.size()) {
          sink.done();
        } else {
          sink.write(chunk.data(), chunk.size());
        }
        return true;
      },
      "application/json");
  ASSERT_TRUE(chunked) << httplib::to_string(chunked.error());
  EXPECT_EQ(chunked->status, 413);
  EXPECT_TRUE(has(errorOf(*chunked), "limit of 1024 bytes")) << chunked->body;

  // Exactly the limit: read and handled; one byte more: 413.
  std::string body = R"({"yaml": "drive: {stop_distance: 2}"})";
  body.insert(1, 1024 - body.size(), ' ');
  ASSERT_EQ(body.size(), 1024U);
  const httplib::Result at = post("/api/parameters", body);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->status, 200) << at->body;
  const httplib::Result above = post("/api/parameters", " " + body);
  ASSERT_TRUE(above);
  EXPECT_EQ(above->status, 413) << above->body;
  // Unknown paths read their bodies within the limit too.
  const httplib::Result elsewhere = post("/api/nothing", std::string(4096, 'x'));
  ASSERT_TRUE(elsewhere);
  EXPECT_EQ(elsewhere->status, 413);
}

TEST_F(OperatorHttp, MalformedQueryValuesAre400NamingTheParameter) {
  start();
  for (const char* since : {"abc", "NaN", "nan", "inf", "1e999", "12abc", "", "%201"}) {
    const httplib::Result r = get(std::string("/api/state?since=") + since);
    ASSERT_TRUE(r) << since;
    EXPECT_EQ(r->status, 400) << since << ": " << r->body;
    EXPECT_EQ(errorOf(*r), "query parameter since must be a finite number (rover time, s)")
        << since;
    expectNoInternals(*r);
  }
  for (const char* since : {"-5", "12.25", "-1e%2B300"}) {  // the last: the page's -1e+300
    const httplib::Result r = get(std::string("/api/state?since=") + since);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << since << ": " << r->body;
  }
  for (const char* index : {"99999999999999999999999", "-1", "NaN", "1.5", "", "1e3"}) {
    const httplib::Result r = get(std::string("/api/panorama/") + index + ".jpg");
    ASSERT_TRUE(r) << index;
    EXPECT_EQ(r->status, 400) << index << ": " << r->body;
    EXPECT_TRUE(has(errorOf(*r), "the panorama index must be a whole number")) << r->body;
    expectNoInternals(*r);
  }
  const httplib::Result none = get("/api/panorama/0.jpg");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  EXPECT_EQ(errorOf(*none), "no panorama image 0");
  const httplib::Result unknown = get("/api/nothing");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(errorOf(*unknown), "no such page or API path");
}

TEST_F(OperatorHttp, MalformedBodiesAre400NamingTheField) {
  start();
  struct Case {
    const char* path;
    const char* body;
    const char* error;
  };
  const std::vector<Case> cases{
      {"/api/designate", "not json", "the request body is not JSON"},
      {"/api/designate", "{\"u\": 1,", "the request body is not JSON"},
      {"/api/designate", "[1, 2]", "the request body must be a JSON object"},
      {"/api/designate", R"({"u": "x", "v": 1, "stamp": 1})", "field u must be a number"},
      {"/api/designate", R"({"u": 1, "v": 1})", "field stamp is missing"},
      {"/api/designate", R"({"u": 1, "v": 1, "stamp": 1, "approach": "yes"})",
       "field approach must be true or false"},
      {"/api/designate", R"({"u": 1, "v": 1, "stamp": 1e400})",
       "the request body has a number that is not a finite double"},
      {"/api/look", R"({"pan_deg": 1})", "field tilt_deg is missing"},
      {"/api/parameters", R"({"yaml": 5})", "field yaml must be a string"},
      {"/api/sequence", R"({"u": 1, "v": 1, "stamp": 1, "pan_deg": [1, "x"]})",
       "field pan_deg must be an array of numbers"},
  };
  for (const Case& c : cases) {
    const httplib::Result r = post(c.path, c.body);
    ASSERT_TRUE(r) << c.body;
    EXPECT_EQ(r->status, 400) << c.body << ": " << r->body;
    EXPECT_EQ(errorOf(*r), c.error) << c.body;
    const json j = json::parse(r->body);
    EXPECT_FALSE(j["queued"].get<bool>());
    EXPECT_EQ(j["message"], c.error);
    expectNoInternals(*r);
  }
  // YAML that is not: refused by the console (409), where and what, no library name.
  const httplib::Result yaml = post("/api/parameters", R"({"yaml": "track: {accept: [1, 2"})");
  ASSERT_TRUE(yaml);
  EXPECT_EQ(yaml->status, 409);
  EXPECT_TRUE(has(json::parse(yaml->body)["message"].get<std::string>(),
                  "refused by the console: the parameter set is not YAML at line 1"))
      << yaml->body;
  expectNoInternals(*yaml);
  const httplib::Result put = client()->Put("/api/state", "{}", "application/json");
  ASSERT_TRUE(put);
  EXPECT_EQ(put->status, 405);
  expectNoInternals(*put);
}

TEST_F(OperatorHttp, AbsurdStampsAreRefusedNamingTheFieldAndItsValue) {
  start();
  const httplib::Result r = post("/api/designate", R"({"u": 320, "v": 240, "stamp": 1e308})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
  const json j = json::parse(r->body);
  const std::string m = j["message"].get<std::string>();
  EXPECT_TRUE(has(m, "stamp = 1e+308 s is outside 0 .. 2147483647 s")) << m;
  EXPECT_FALSE(has(m, "0.000")) << m;
  EXPECT_EQ(j["notice"]["outcome"], "refused");
  EXPECT_EQ(j["notice"]["message"], m);
  const httplib::Result seq =
      post("/api/sequence", R"({"u": 320, "v": 240, "stamp": -3, "pan_deg": [0], "tilt_deg": 0})");
  ASSERT_TRUE(seq);
  EXPECT_EQ(seq->status, 409);
  EXPECT_TRUE(has(seq->body, "stamp = -3 s is outside 0 .. 2147483647 s")) << seq->body;
  EXPECT_TRUE(state()["link"]["uplink"].empty());  // nothing was sent
}

TEST_F(OperatorHttp, EveryAnswerCarriesItsNoticeAndARefusalStaysTheNewest) {
  start();
  const httplib::Result e = post("/api/estop", "{}");
  ASSERT_TRUE(e);
  ASSERT_EQ(e->status, 200) << e->body;
  const json estop = json::parse(e->body)["notice"];
  EXPECT_EQ(estop["outcome"], "pending");
  EXPECT_EQ(estop["box"], "command");

  const httplib::Result d = post("/api/designate", R"({"u": 320, "v": 240, "stamp": 1.5})");
  ASSERT_TRUE(d);
  ASSERT_EQ(d->status, 409) << d->body;
  const json refused = json::parse(d->body)["notice"];
  EXPECT_GT(refused["id"].get<std::uint64_t>(), estop["id"].get<std::uint64_t>());
  EXPECT_EQ(refused["outcome"], "refused");
  EXPECT_TRUE(has(refused["message"].get<std::string>(), "emergency stop in force"));

  // The emergency stop leaves the uplink and reaches the rover: its notice changes, but the
  // newest is still the refusal, as it was posted.
  for (int i = 0; i < 20; ++i) console_.poll();
  const json newest = state()["notices"]["command"];
  EXPECT_EQ(newest, refused);
  // A parameter set goes to its own box.
  const httplib::Result p = post("/api/parameters", R"({"yaml": "drive: {stop_distance: 2}"})");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, 200) << p->body;
  const json after = state()["notices"];
  EXPECT_EQ(after["command"], refused);
  EXPECT_EQ(after["parameters"]["id"], json::parse(p->body)["notice"]["id"]);
}

TEST_F(OperatorHttp, TextFromTheRoverThatIsNotUtf8DoesNotBreakTheState) {
  start();
  // The rover's servo status with a message that is not UTF-8 (a refusal may quote what it was
  // sent): the state is still served, the bytes replaced.
  tr::Participant rover(tr::test::testDomainOptions());
  const tr::Topic<tr::ServoStatusMsg> topic(rover,
                                            tr::topicName(options().ns, tr::topic::kServoStatus));
  tr::Writer<tr::ServoStatusMsg> writer(rover, topic, tr::stateQos());
  robot::ServoStatus s;
  s.time = 1.0;
  s.state = "idle";
  s.message = "refused: unknown key 'a\xff\xfe'";
  ASSERT_TRUE(tr::test::eventually(
      [&] {
        tr::Owned<tr::ServoStatusMsg> m;
        tr::toMessage(s, m);
        writer.write(*m);
        console_.poll();
        return !console_.state(-1e300)["log"].empty();
      },
      10.0));
  const httplib::Result r = get("/api/state");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  const json j = json::parse(r->body);
  EXPECT_EQ(j["status"]["message"], "refused: unknown key 'a\ufffd\ufffd'");
}

}  // namespace
}  // namespace vsr::operatorapp
