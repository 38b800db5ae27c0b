// SPDX-License-Identifier: GPL-2.0-or-later
#include "console.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <variant>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "vsrover/core/error.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"

namespace vsr::operatorapp {
namespace {

namespace tr = vsr::transport;
using nlohmann::json;
using SteadyClock = std::chrono::steady_clock;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fmt(double v, int decimals = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

json num(double v) {
  return std::isfinite(v) ? json(v) : json();
}

std::string joinNs(const std::string& ns, const std::string& child) {
  return ns.empty() ? child : ns + "/" + child;
}

std::string encodeJpeg(const GrayImage& img, int quality) {
  if (img.empty()) return {};
  const cv::Mat m(img.height(), img.width(), CV_8UC1, const_cast<std::uint8_t*>(img.data()));
  std::vector<std::uint8_t> buf;
  cv::imencode(".jpg", m, buf, {cv::IMWRITE_JPEG_QUALITY, quality});
  return std::string(buf.begin(), buf.end());
}

tr::ParameterAnswer toAnswer(const tr::ParameterStatusMsg& m) {
  return tr::ParameterAnswer{m.revision, m.accepted, tr::toString(m.message),
                             tr::toString(m.effective_yaml)};
}

// The console's fields of the servo's parameters, from the YAML it echoes.
json servoFields(const std::string& yaml) {
  json f = json::object();
  try {
    const YAML::Node n = YAML::Load(yaml);
    auto get = [&](const char* key, std::initializer_list<const char*> path) {
      YAML::Node x = n;
      for (const char* p : path) {
        if (!x.IsMap() || !x[p]) return;
        x.reset(x[p]);  // (operator= would assign into the document)
      }
      if (x.IsSequence()) {
        json a = json::array();
        for (const auto& e : x) a.push_back(e.as<double>());
        f[key] = a;
      } else if (x.IsScalar()) {
        try {
          f[key] = x.as<double>();
        } catch (const YAML::Exception&) {
          f[key] = x.as<std::string>();
        }
      }
    };
    get("stop_distance", {"drive", "stop_distance"});
    get("max_speed", {"limits", "max_speed"});
    get("dog", {"track", "front_end", "dog"});
    get("template_size", {"track", "template_size"});
    get("subsample", {"track", "front_end", "subsample"});
    get("min_score", {"track", "accept", "min_score"});
    get("refresh_policy", {"track", "refresh", "policy"});
  } catch (const YAML::Exception&) {
    // Not YAML: no fields (the raw text is shown).
  }
  return f;
}

struct DownImage {
  double stamp = 0.0;
  int width = 0, height = 0;
  std::string jpeg;
};
struct DownAnswer {
  std::string node;
  tr::ParameterAnswer answer;
};
struct DownPanorama {
  double stamp = 0.0;
  std::string label;
  std::string jpeg;
};
struct DownReport {
  std::string yaml;
};
using Down = std::variant<DownImage, robot::ServoStatus, DownAnswer, tr::SimTruth, robot::HeadState,
                          DownPanorama, DownReport>;

struct Up {
  std::string label;
  std::function<void()> send;
};

}  // namespace

void LinkOptions::validate() const {
  if (!(uplink >= 0.0 && uplink <= 7200.0)) {
    throw InvalidArgument("link uplink delay " + fmt(uplink) + " s is outside 0 .. 7200 s");
  }
  if (!(downlink >= 0.0 && downlink <= 7200.0)) {
    throw InvalidArgument("link downlink delay " + fmt(downlink) + " s is outside 0 .. 7200 s");
  }
}

void ConsoleOptions::validate() const {
  link.validate();
  tr::validateNamespace(ns);
  if (!worldNs.empty()) tr::validateNamespace(worldNs);
  if (!(imageRate >= 0.1 && imageRate <= 30.0)) {
    throw InvalidArgument("console image_rate " + fmt(imageRate) + " Hz is outside 0.1 .. 30 Hz");
  }
  if (jpegQuality < 10 || jpegQuality > 100) {
    throw InvalidArgument("console jpeg_quality " + std::to_string(jpegQuality) +
                          " is outside 10 .. 100");
  }
  if (historyLimit < 100 || historyLimit > 100000) {
    throw InvalidArgument("console history_limit " + std::to_string(historyLimit) +
                          " is outside 100 .. 100000");
  }
}

json CommandReceipt::toJson() const {
  return {{"queued", queued}, {"message", message}, {"due", num(due)}};
}

struct Console::Impl {
  Impl(const tr::Participant& p, const ConsoleOptions& o)
      : options(o),
        worldNs(o.worldNs.empty() ? joinNs(o.ns, "sim") : o.worldNs),
        clockTopic(p, tr::topicName(o.ns, tr::topic::kClock)),
        imageTopic(p, tr::topicName(o.ns, tr::topic::kLeftImage)),
        statusTopic(p, tr::topicName(o.ns, tr::topic::kServoStatus)),
        truthTopic(p, tr::topicName(worldNs, tr::topic::kTruth)),
        designationTopic(p, tr::topicName(o.ns, tr::topic::kDesignation)),
        reportTopic(p, tr::topicName(o.ns, "vsrover/sequence/report")),
        panoramaTopic(p, tr::topicName(o.ns, "vsrover/sequence/panorama")),
        clockReader(p, clockTopic, tr::sensorQos()),
        imageReader(p, imageTopic, tr::sensorQos()),
        statusReader(p, statusTopic, deep(tr::stateQos())),
        truthReader(p, truthTopic, tr::stateQos()),
        reportReader(p, reportTopic, tr::latchedQos()),
        panoramaReader(p, panoramaTopic, deep(tr::stateQos())),
        designationWriter(p, designationTopic, tr::latchedQos()),
        head(p, tr::DdsPanTiltOptions{o.ns, 0.3}),
        uplink(o.link.uplink),
        downlink(o.link.downlink),
        wall0(SteadyClock::now()) {
    for (const char* node : {"servo", "drive", "sequence"}) {
      params.emplace(node, std::make_unique<ParamChannel>(p, o.ns, node));
    }
  }

  static tr::QosProfile deep(tr::QosProfile q) {
    q.depth = 256;
    return q;
  }

  struct ParamChannel {
    ParamChannel(const tr::Participant& p, const std::string& ns, const std::string& node)
        : setTopic(p, tr::parametersTopic(ns, node)),
          statusTopic(p, tr::parameterStatusTopic(ns, node)),
          writer(p, setTopic, tr::latchedQos()),
          reader(p, statusTopic, tr::latchedQos()) {}
    tr::Topic<tr::ParametersMsg> setTopic;
    tr::Topic<tr::ParameterStatusMsg> statusTopic;
    tr::Writer<tr::ParametersMsg> writer;
    tr::Reader<tr::ParameterStatusMsg> reader;
    std::uint32_t seen = 0;     // highest revision answered (rover side, not delayed)
    std::uint32_t written = 0;  // highest revision written
    void send(const std::string& yaml) {
      const std::uint32_t rev = std::max(seen, written) + 1;
      written = rev;
      tr::Owned<tr::ParametersMsg> m;
      m->header.stamp = tr::toTimeMsg(tr::realtimeNow());
      m->revision = rev;
      tr::setString(m->yaml, yaml);
      writer.write(*m);
    }
  };

  double nowLocked() const {
    if (haveClock) return simNow;
    return std::chrono::duration<double>(SteadyClock::now() - wall0).count();
  }

  void log(const std::string& source, const std::string& text) {
    logEntries.push_back({{"t", num(nowLocked())}, {"source", source}, {"text", text}});
    if (logEntries.size() > 2000) logEntries.erase(logEntries.begin(), logEntries.begin() + 500);
  }

  CommandReceipt queue(const std::string& label, std::function<void()> send) {
    const double t = nowLocked();
    uplink.push(t, Up{label, std::move(send)});
    CommandReceipt r;
    r.queued = true;
    r.due = t + uplink.delay();
    r.message = label + (uplink.delay() > 0.0
                             ? ": on the uplink, reaches the rover at t = " + fmt(r.due, 1) + " s"
                             : ": sent");
    log("console", r.message);
    return r;
  }

  void writeDesignation(const robot::Designation& d) {
    tr::Owned<tr::DesignationMsg> m;
    tr::toMessage(d, m);
    designationWriter.write(*m);
  }

  void receive();                          // DDS -> downlink
  void deliver(Down&& d, double entered);  // downlink -> ground view

  ConsoleOptions options;
  std::string worldNs;
  tr::Topic<tr::ClockMsg> clockTopic;
  tr::Topic<tr::ImageMsg> imageTopic;
  tr::Topic<tr::ServoStatusMsg> statusTopic;
  tr::Topic<tr::SimTruthMsg> truthTopic;
  tr::Topic<tr::DesignationMsg> designationTopic;
  tr::Topic<tr::ParametersMsg> reportTopic;
  tr::Topic<tr::ImageMsg> panoramaTopic;
  tr::Reader<tr::ClockMsg> clockReader;
  tr::Reader<tr::ImageMsg> imageReader;
  tr::Reader<tr::ServoStatusMsg> statusReader;
  tr::Reader<tr::SimTruthMsg> truthReader;
  tr::Reader<tr::ParametersMsg> reportReader;
  tr::Reader<tr::ImageMsg> panoramaReader;
  tr::Writer<tr::DesignationMsg> designationWriter;
  tr::DdsPanTilt head;
  std::map<std::string, std::unique_ptr<ParamChannel>> params;

  mutable std::mutex mutex;
  DelayLine<Up> uplink;
  DelayLine<Down> downlink;
  SteadyClock::time_point wall0;
  bool haveClock = false;
  double simNow = 0.0;
  double lastImageIn = -1e300;
  double lastHeadIn = -1e300;
  std::uint32_t nextId = 1;
  bool emergency = false;
  std::string driveStartupYaml;

  // The ground view (what came down).
  DownImage image;
  std::uint64_t imageSeq = 0;
  std::optional<robot::ServoStatus> status;
  std::optional<tr::SimTruth> truthNow;
  std::optional<robot::HeadState> headNow;
  std::map<std::string, tr::ParameterAnswer> answers;
  std::vector<DownPanorama> panorama;
  std::vector<std::string> reports;
  json history = {{"t", json::array()},
                  {"score", json::array()},
                  {"range", json::array()},
                  {"state", json::array()},
                  {"tracking", json::array()}};
  json trajectory = {
      {"t", json::array()}, {"x", json::array()}, {"y", json::array()}, {"yaw", json::array()}};
  std::vector<json> logEntries;
  std::uint32_t lastDesignationSent = 0;
  json designation = json::object();  // the last one sent and what became of it
  double lastHistoryT = -1e300;
  double lastTrajT = -1e300;
};

void Console::Impl::receive() {
  clockReader.take([&](const tr::ClockMsg& m, const tr::SampleMeta&) {
    const double t = tr::toSeconds(m.clock);
    if (!haveClock || t > simNow) simNow = t;
    haveClock = true;
  });
  const double now = nowLocked();
  imageReader.take([&](const tr::ImageMsg& m, const tr::SampleMeta&) {
    const double stamp = tr::toSeconds(m.header.stamp);
    if (stamp - lastImageIn < 1.0 / options.imageRate - 1e-6) return;
    GrayImage img;
    if (!tr::copyImage(m, img).empty()) return;
    lastImageIn = stamp;
    downlink.push(
        now, DownImage{stamp, img.width(), img.height(), encodeJpeg(img, options.jpegQuality)});
  });
  statusReader.take([&](const tr::ServoStatusMsg& m, const tr::SampleMeta&) {
    downlink.push(now, tr::fromMessage(m));
  });
  truthReader.take([&](const tr::SimTruthMsg& m, const tr::SampleMeta&) {
    downlink.push(now, tr::fromMessage(m));
  });
  for (auto& entry : params) {
    const std::string& n = entry.first;
    ParamChannel& ch = *entry.second;
    ch.reader.take([&](const tr::ParameterStatusMsg& m, const tr::SampleMeta&) {
      const tr::ParameterAnswer a = toAnswer(m);
      ch.seen = std::max(ch.seen, a.revision);
      if (n == "drive" && a.revision == 0) driveStartupYaml = a.effectiveYaml;
      downlink.push(now, DownAnswer{n, a});
    });
  }
  reportReader.take([&](const tr::ParametersMsg& m, const tr::SampleMeta&) {
    downlink.push(now, DownReport{tr::toString(m.yaml)});
  });
  panoramaReader.take([&](const tr::ImageMsg& m, const tr::SampleMeta&) {
    GrayImage img;
    if (!tr::copyImage(m, img).empty()) return;
    downlink.push(now, DownPanorama{tr::toSeconds(m.header.stamp), tr::toString(m.header.frame_id),
                                    encodeJpeg(img, options.jpegQuality)});
  });
  const robot::HeadState h = head.state();
  if (h.time > lastHeadIn + 0.1) {
    lastHeadIn = h.time;
    downlink.push(now, h);
  }
}

void Console::Impl::deliver(Down&& d, double /*entered*/) {
  const int limit = options.historyLimit;
  auto push = [limit](json& series, std::initializer_list<std::pair<const char*, json>> values) {
    for (const auto& [k, v] : values) {
      json& a = series[k];
      a.push_back(v);
      if (static_cast<int>(a.size()) > limit) a.erase(a.begin(), a.begin() + limit / 4);
    }
  };
  if (auto* img = std::get_if<DownImage>(&d)) {
    image = std::move(*img);
    ++imageSeq;
  } else if (auto* s = std::get_if<robot::ServoStatus>(&d)) {
    if (!status || s->message != status->message) {
      log("rover", "[" + s->state + "] " + s->message);
      // What became of the designation sent last.
      const std::string name = "designation " + std::to_string(lastDesignationSent);
      if (lastDesignationSent != 0 && s->message.rfind(name + " ", 0) == 0) {
        const bool refused = s->message.find(" refused") != std::string::npos;
        designation["outcome"] = refused ? "refused" : "accepted";
        designation["message"] = s->message;
      }
    }
    if (s->time - lastHistoryT >= 0.2 || !status || s->state != status->state) {
      lastHistoryT = s->time;
      push(history, {{"t", num(s->time)},
                     {"score", num(s->tracking ? s->score : std::nan(""))},
                     {"range", num(s->range > 0.0 ? s->range : std::nan(""))},
                     {"state", s->state},
                     {"tracking", s->tracking}});
    }
    status = *s;
  } else if (auto* a = std::get_if<DownAnswer>(&d)) {
    const auto old = answers.find(a->node);
    if (old == answers.end() || old->second.revision != a->answer.revision) {
      log("rover", a->node + " parameters revision " + std::to_string(a->answer.revision) + ": " +
                       (a->answer.accepted ? "accepted" : "refused: " + a->answer.message));
    }
    answers[a->node] = a->answer;
  } else if (auto* t = std::get_if<tr::SimTruth>(&d)) {
    if (t->time - lastTrajT >= 0.5) {
      lastTrajT = t->time;
      push(trajectory,
           {{"t", num(t->time)}, {"x", num(t->x)}, {"y", num(t->y)}, {"yaw", num(t->yaw)}});
    }
    truthNow = *t;
  } else if (auto* h = std::get_if<robot::HeadState>(&d)) {
    headNow = *h;
  } else if (auto* p = std::get_if<DownPanorama>(&d)) {
    log("rover", "panorama image " + std::to_string(panorama.size() + 1) + " (" + p->label + ")");
    panorama.push_back(std::move(*p));
  } else if (auto* r = std::get_if<DownReport>(&d)) {
    log("rover", "sequence report:\n" + r->yaml);
    reports.push_back(r->yaml);
  }
}

Console::Console(const tr::Participant& participant, const ConsoleOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(participant, options);
}

Console::~Console() = default;

void Console::poll() {
  std::vector<Up> due;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->receive();
    const double now = impl_->nowLocked();
    impl_->downlink.release(
        now, [&](Down&& d, double entered) { impl_->deliver(std::move(d), entered); });
    impl_->uplink.release(now, [&](Up&& u, double) { due.push_back(std::move(u)); });
    for (Up& u : due) {
      try {
        u.send();
        impl_->log("link", u.label + ": reached the rover");
      } catch (const std::exception& e) {
        impl_->log("link", u.label + ": could not be sent: " + e.what());
      }
    }
  }
}

double Console::now() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->nowLocked();
}

json Console::truth() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->truthNow) return nullptr;
  const tr::SimTruth& t = *impl_->truthNow;
  return {{"t", t.time},
          {"x", t.x},
          {"y", t.y},
          {"yaw", t.yaw},
          {"odometer", t.odometer},
          {"range", t.range},
          {"ground_distance", t.groundDistance},
          {"target_in_image", t.targetInImage},
          {"target_u", t.targetU},
          {"target_v", t.targetV}};
}

json Console::state(double since) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const Impl& m = *impl_;
  json s;
  s["time"] = num(m.nowLocked());
  s["sim_clock"] = m.haveClock;
  json up = json::array();
  for (const auto& e : m.uplink.entries()) {
    up.push_back({{"label", e.item.label}, {"sent", e.entered}, {"due", e.due}});
  }
  s["link"] = {{"uplink_delay", m.uplink.delay()},
               {"downlink_delay", m.downlink.delay()},
               {"uplink", up},
               {"downlink_items", m.downlink.size()}};
  s["image"] = {{"seq", m.imageSeq},
                {"stamp", num(m.image.stamp)},
                {"width", m.image.width},
                {"height", m.image.height}};
  if (m.status) {
    const robot::ServoStatus& x = *m.status;
    s["status"] = {{"time", x.time},
                   {"designation_id", x.designationId},
                   {"state", x.state},
                   {"tracking", x.tracking},
                   {"u", x.u},
                   {"v", x.v},
                   {"score", x.score},
                   {"range", x.range},
                   {"range_sigma", x.rangeSigma},
                   {"pan", x.pan},
                   {"tilt", x.tilt},
                   {"v_command", x.vCommand},
                   {"w_command", x.wCommand},
                   {"parameters_revision", x.parametersRevision},
                   {"message", x.message}};
  } else {
    s["status"] = nullptr;
  }
  if (m.headNow) {
    s["head"] = {{"pan_deg", m.headNow->pan / kDeg}, {"tilt_deg", m.headNow->tilt / kDeg}};
  } else {
    s["head"] = nullptr;
  }
  // History after `since`.
  auto tail = [since](const json& series) {
    const json& t = series["t"];
    std::size_t from = 0;
    while (from < t.size() && !t[from].is_null() && t[from].get<double>() <= since) ++from;
    json out = json::object();
    for (const auto& [k, v] : series.items()) {
      out[k] = json(std::vector<json>(v.begin() + static_cast<std::ptrdiff_t>(from), v.end()));
    }
    return out;
  };
  s["history"] = tail(m.history);
  s["trajectory"] = tail(m.trajectory);
  if (m.truthNow) {
    s["truth"] = {{"t", m.truthNow->time},
                  {"x", m.truthNow->x},
                  {"y", m.truthNow->y},
                  {"yaw", m.truthNow->yaw},
                  {"odometer", m.truthNow->odometer},
                  {"range", m.truthNow->range},
                  {"target_in_image", m.truthNow->targetInImage},
                  {"target_u", m.truthNow->targetU},
                  {"target_v", m.truthNow->targetV}};
  } else {
    s["truth"] = nullptr;
  }
  json params = json::object();
  for (const auto& [node, a] : m.answers) {
    params[node] = {{"revision", a.revision},
                    {"accepted", a.accepted},
                    {"message", a.message},
                    {"yaml", a.effectiveYaml}};
    if (node == "servo") params[node]["fields"] = servoFields(a.effectiveYaml);
  }
  s["parameters"] = params;
  s["designation"] = m.designation;
  s["emergency_stop"] = m.emergency;
  json pano = json::array();
  for (std::size_t i = 0; i < m.panorama.size(); ++i) {
    pano.push_back({{"index", i}, {"stamp", m.panorama[i].stamp}, {"label", m.panorama[i].label}});
  }
  s["panorama"] = pano;
  s["reports"] = m.reports;
  s["log"] = m.logEntries.size() > 200
                 ? json(std::vector<json>(m.logEntries.end() - 200, m.logEntries.end()))
                 : json(m.logEntries);
  return s;
}

std::string Console::imageJpeg(std::uint64_t* seq, double* stamp) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (seq) *seq = impl_->imageSeq;
  if (stamp) *stamp = impl_->image.stamp;
  return impl_->image.jpeg;
}

std::string Console::templateJpeg() const {
  std::string jpeg;
  double u = 0.0, v = 0.0;
  int w = 64, h = 60;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    const Impl& m = *impl_;
    if (!m.status || !m.status->tracking || m.image.jpeg.empty()) return {};
    jpeg = m.image.jpeg;
    u = m.status->u;
    v = m.status->v;
    const auto a = m.answers.find("servo");
    if (a != m.answers.end()) {
      const json f = servoFields(a->second.effectiveYaml);
      // The template is in the tracker's subsampled image: scale it to the full image.
      if (f.contains("template_size") && f["template_size"].size() == 2) {
        double sx = 1.0, sy = 1.0;
        if (f.contains("subsample") && f["subsample"].is_array() && f["subsample"].size() == 2) {
          sx = m.image.width / f["subsample"][0].get<double>();
          sy = m.image.height / f["subsample"][1].get<double>();
        }
        w = static_cast<int>(std::lround(f["template_size"][0].get<double>() * sx));
        h = static_cast<int>(std::lround(f["template_size"][1].get<double>() * sy));
      }
    }
  }
  const std::vector<std::uint8_t> buf(jpeg.begin(), jpeg.end());
  const cv::Mat img = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
  if (img.empty()) return {};
  const cv::Rect r(static_cast<int>(std::lround(u)) - w / 2,
                   static_cast<int>(std::lround(v)) - h / 2, w, h);
  const cv::Rect clipped = r & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.area() <= 0) return {};
  std::vector<std::uint8_t> out;
  cv::imencode(".jpg", img(clipped), out, {cv::IMWRITE_JPEG_QUALITY, 90});
  return std::string(out.begin(), out.end());
}

std::string Console::panoramaJpeg(std::size_t index) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return index < impl_->panorama.size() ? impl_->panorama[index].jpeg : std::string();
}

CommandReceipt Console::designate(double u, double v, double stamp, bool approach,
                                  double stoppingDistance) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  CommandReceipt r;
  if (m.emergency) {
    r.message = "refused by the console: emergency stop in force (reset it first)";
    return r;
  }
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(stamp)) {
    r.message = "refused by the console: the pixel and the image stamp must be numbers";
    return r;
  }
  robot::Designation d;
  d.id = m.nextId++;
  d.action = approach ? robot::DesignationAction::kApproach : robot::DesignationAction::kFixate;
  d.time = stamp;
  d.u = u;
  d.v = v;
  d.stoppingDistance = std::isfinite(stoppingDistance) ? stoppingDistance : 0.0;
  m.lastDesignationSent = d.id;
  m.designation = {{"id", d.id},
                   {"u", u},
                   {"v", v},
                   {"stamp", stamp},
                   {"action", approach ? "approach" : "fixate"},
                   {"outcome", "pending"},
                   {"message", ""}};
  return m.queue("designation " + std::to_string(d.id) + " (" + fmt(u, 1) + ", " + fmt(v, 1) +
                     ") " + (approach ? "approach" : "fixate"),
                 [&m, d] { m.writeDesignation(d); });
}

CommandReceipt Console::approach() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  CommandReceipt r;
  if (m.emergency) {
    r.message = "refused by the console: emergency stop in force (reset it first)";
    return r;
  }
  robot::Designation d;
  d.id = m.nextId++;
  d.action = robot::DesignationAction::kApproach;
  d.time = m.image.stamp;
  d.u = std::nan("");
  d.v = std::nan("");
  return m.queue("designation " + std::to_string(d.id) + ": drive to the target",
                 [&m, d] { m.writeDesignation(d); });
}

CommandReceipt Console::stop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  robot::Designation d;
  d.id = m.nextId++;
  d.action = robot::DesignationAction::kCancel;
  // Stamped with the rover's newest frame known here: a cancel must not be refused as stale.
  d.time = m.status ? m.status->time : m.image.stamp;
  return m.queue("designation " + std::to_string(d.id) + ": stop", [&m, d]() mutable {
    if (m.status) d.time = std::max(d.time, m.status->time);
    m.writeDesignation(d);
  });
}

CommandReceipt Console::emergencyStop() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->emergency = true;
  }
  CommandReceipt r = stop();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  return m.queue("EMERGENCY STOP: drive max_speed 0, max_turn_rate 0",
                 [&m] { m.params.at("drive")->send("max_speed: 0\nmax_turn_rate: 0\n"); });
}

CommandReceipt Console::resetEmergencyStop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  CommandReceipt r;
  if (!m.emergency) {
    r.message = "no emergency stop in force";
    return r;
  }
  std::string restore;
  try {
    const YAML::Node n = YAML::Load(m.driveStartupYaml);
    restore = "max_speed: " + n["max_speed"].as<std::string>() +
              "\nmax_turn_rate: " + n["max_turn_rate"].as<std::string>() + "\n";
  } catch (const YAML::Exception&) {
    r.message = "cannot reset: vsr-drive's start-up parameters were not seen";
    return r;
  }
  m.emergency = false;
  return m.queue("reset emergency stop: drive " + restore.substr(0, restore.size() - 1),
                 [&m, restore] { m.params.at("drive")->send(restore); });
}

CommandReceipt Console::lookAt(double panDeg, double tiltDeg) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  CommandReceipt r;
  if (!std::isfinite(panDeg) || !std::isfinite(tiltDeg)) {
    r.message = "refused by the console: pan and tilt must be numbers";
    return r;
  }
  if (m.status && (m.status->state == "arrived" || m.status->state == "aborted")) {
    // The servo still fixates (arrived) or holds (aborted) the head: release it first.
    const std::uint32_t id = m.nextId++;
    m.queue("sequence " + std::to_string(id) + ": release the head", [&m, id] {
      m.params.at("sequence")->send("id: " + std::to_string(id) + "\nrelease: true\n");
    });
  }
  const double pan = panDeg * kDeg, tilt = tiltDeg * kDeg;
  return m.queue("head to pan " + fmt(panDeg, 1) + " deg, tilt " + fmt(tiltDeg, 1) + " deg",
                 [&m, pan, tilt] { m.head.commandAngles(pan, tilt); });
}

CommandReceipt Console::setServoParameters(const std::string& yaml) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  CommandReceipt r;
  try {
    const YAML::Node n = YAML::Load(yaml);
    if (!n.IsMap()) {
      r.message = "refused by the console: the parameter set must be a YAML mapping";
      return r;
    }
  } catch (const YAML::Exception& e) {
    r.message = std::string("refused by the console: not YAML: ") + e.what();
    return r;
  }
  return m.queue("servo parameters", [&m, yaml] { m.params.at("servo")->send(yaml); });
}

CommandReceipt Console::uploadSequence(double u, double v, double stamp, double stoppingDistance,
                                       const std::vector<double>& pansDeg, double tiltDeg) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  CommandReceipt r;
  if (m.emergency) {
    r.message = "refused by the console: emergency stop in force (reset it first)";
    return r;
  }
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(stamp) || pansDeg.empty() ||
      !std::isfinite(tiltDeg)) {
    r.message =
        "refused by the console: a sequence needs a pixel, the image stamp, pan angles "
        "and a tilt";
    return r;
  }
  const std::uint32_t id = m.nextId++;
  std::ostringstream y;
  y.precision(10);
  y << "id: " << id << "\nsteps:\n  - approach: {u: " << u << ", v: " << v << ", time: " << stamp
    << ", stopping_distance: " << (std::isfinite(stoppingDistance) ? stoppingDistance : 0.0)
    << "}\n  - panorama: {pan_deg: [";
  for (std::size_t i = 0; i < pansDeg.size(); ++i) y << (i ? ", " : "") << pansDeg[i];
  y << "], tilt_deg: " << tiltDeg << "}\n  - report: {}\n";
  const std::string yaml = y.str();
  m.lastDesignationSent = id;
  m.designation = {{"id", id},
                   {"u", u},
                   {"v", v},
                   {"stamp", stamp},
                   {"action", "sequence"},
                   {"outcome", "pending"},
                   {"message", ""}};
  return m.queue("sequence " + std::to_string(id) + ": approach (" + fmt(u, 1) + ", " + fmt(v, 1) +
                     "), panorama of " + std::to_string(pansDeg.size()) + " images, report",
                 [&m, yaml] { m.params.at("sequence")->send(yaml); });
}

}  // namespace vsr::operatorapp
