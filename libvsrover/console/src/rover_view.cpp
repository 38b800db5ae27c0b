// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/console/rover_view.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string_view>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "json_number.h"

#include "vsrover/core/units.h"

namespace vsr::console {
namespace {

using detail::num;
using nlohmann::json;

// The points of every series of \p series after time `since` (its "t" series).
json tail(const json& series, double since) {
  const json& t = series["t"];
  std::size_t from = 0;
  while (from < t.size() && !t[from].is_null() && t[from].get<double>() <= since) ++from;
  json out = json::object();
  for (const auto& [k, v] : series.items()) {
    out[k] = json(std::vector<json>(v.begin() + static_cast<std::ptrdiff_t>(from), v.end()));
  }
  return out;
}

json statusJson(const robot::ServoStatus& x) {
  return {{"time", x.time},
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
}

// Awaits kept per kind: the latest commands' (older ones are left pending).
constexpr std::size_t kAwaitsKept = 16;

template <class T>
void keepLatest(std::vector<T>& v) {
  if (v.size() > kAwaitsKept)
    v.erase(v.begin(), v.end() - static_cast<std::ptrdiff_t>(kAwaitsKept));
}

// Whether \p text starts with \p prefix.
bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

}  // namespace

RoverView::RoverView(int historyLimit)
    : historyLimit_(historyLimit),
      history_({{"t", json::array()},
                {"score", json::array()},
                {"range", json::array()},
                {"state", json::array()},
                {"tracking", json::array()}}),
      trajectory_({{"t", json::array()},
                   {"x", json::array()},
                   {"y", json::array()},
                   {"yaw", json::array()}}) {}

void RoverView::log(double now, const std::string& source, const std::string& text) {
  log_.push_back({{"t", num(now)}, {"source", source}, {"text", text}});
  if (log_.size() > 2000) log_.erase(log_.begin(), log_.begin() + 500);
}

void RoverView::designationSent(std::uint32_t id, double u, double v, double stamp,
                                const std::string& action) {
  lastDesignationSent_ = id;
  designation_ = {{"id", id},       {"u", u},           {"v", v},
                  {"stamp", stamp}, {"action", action}, {"outcome", "pending"},
                  {"message", ""}};
}

void RoverView::awaitDesignation(std::uint32_t id, std::uint64_t notice) {
  designationAwaits_[id] = notice;
  while (designationAwaits_.size() > kAwaitsKept)
    designationAwaits_.erase(designationAwaits_.begin());
}

void RoverView::awaitParameterAnswer(const std::string& node, std::uint32_t revision,
                                     std::uint64_t notice, const std::string& what,
                                     bool refusalOnly) {
  parameterAwaits_.push_back(ParameterAwait{node, revision, notice, what, refusalOnly});
  keepLatest(parameterAwaits_);
}

void RoverView::awaitHeadAnswer(std::uint64_t notice, const std::string& label, double pan,
                                double tilt, const transport::HeadStatusReport& before) {
  headAwaits_.push_back(HeadAwait{notice, label, pan, tilt, before});
  keepLatest(headAwaits_);
}

void RoverView::append(json& series, const json& point) const {
  for (const auto& [k, v] : point.items()) {
    json& a = series[k];
    a.push_back(v);
    if (static_cast<int>(a.size()) > historyLimit_) {
      a.erase(a.begin(), a.begin() + historyLimit_ / 4);
    }
  }
}

void RoverView::deliver(Down&& item, double now) {
  if (auto* img = std::get_if<DownImage>(&item)) {
    image_ = std::move(*img);
    ++imageSeq_;
  } else if (auto* s = std::get_if<robot::ServoStatus>(&item)) {
    deliverStatus(*s, now);
  } else if (auto* a = std::get_if<DownAnswer>(&item)) {
    deliverAnswer(std::move(*a), now);
  } else if (auto* t = std::get_if<transport::SimTruth>(&item)) {
    deliverTruth(*t);
  } else if (auto* h = std::get_if<robot::HeadState>(&item)) {
    head_ = *h;
  } else if (auto* p = std::get_if<DownPanorama>(&item)) {
    log(now, "rover",
        "panorama image " + std::to_string(panorama_.size() + 1) + " (" + p->label + ")");
    panorama_.push_back(std::move(*p));
  } else if (auto* r = std::get_if<DownReport>(&item)) {
    log(now, "rover", "sequence report:\n" + r->yaml);
    reports_.push_back(r->yaml);
  } else if (auto* hs = std::get_if<transport::HeadStatusReport>(&item)) {
    deliverHeadStatus(*hs, now);
  }
}

void RoverView::deliverStatus(const robot::ServoStatus& s, double now) {
  if (!status_ || s.message != status_->message) {
    log(now, "rover", "[" + s.state + "] " + s.message);
    // What became of the designation sent last.
    const std::string name = "designation " + std::to_string(lastDesignationSent_);
    if (lastDesignationSent_ != 0 && s.message.rfind(name + " ", 0) == 0) {
      const bool refused = s.message.find(" refused") != std::string::npos;
      designation_["outcome"] = refused ? "refused" : "accepted";
      designation_["message"] = s.message;
    }
    // The notices of the designations waiting for the servo's answer.
    for (auto it = designationAwaits_.begin(); it != designationAwaits_.end(); ++it) {
      const std::string prefix = "designation " + std::to_string(it->first) + " ";
      if (!startsWith(s.message, prefix)) continue;
      const std::string_view verdict = std::string_view(s.message).substr(prefix.size());
      const bool accepted = startsWith(verdict, "accepted");
      if (!accepted && !startsWith(verdict, "refused") && !startsWith(verdict, "ignored")) break;
      notices_.update(it->second, now,
                      accepted ? NoticeOutcome::kAccepted : NoticeOutcome::kRefused, s.message);
      designationAwaits_.erase(it);
      break;
    }
  }
  if (s.time - lastHistoryT_ >= 0.2 || !status_ || s.state != status_->state) {
    lastHistoryT_ = s.time;
    append(history_, {{"t", num(s.time)},
                      {"score", num(s.tracking ? s.score : std::nan(""))},
                      {"range", num(s.range > 0.0 ? s.range : std::nan(""))},
                      {"state", s.state},
                      {"tracking", s.tracking}});
  }
  status_ = s;
}

void RoverView::deliverAnswer(DownAnswer&& a, double now) {
  const auto old = answers_.find(a.node);
  if (old == answers_.end() || old->second.revision != a.answer.revision) {
    log(now, "rover",
        a.node + " parameters revision " + std::to_string(a.answer.revision) + ": " +
            (a.answer.accepted ? "accepted" : "refused: " + a.answer.message));
  }
  for (auto it = parameterAwaits_.begin(); it != parameterAwaits_.end(); ++it) {
    if (it->node != a.node || it->revision != a.answer.revision) continue;
    if (a.answer.accepted && it->refusalOnly) {
      parameterAwaits_.erase(it);
      break;
    }
    const std::string name = "rover: " + a.node + " parameters revision " +
                             std::to_string(a.answer.revision) +
                             (it->what.empty() ? "" : " (" + it->what + ")");
    notices_.update(
        it->notice, now, a.answer.accepted ? NoticeOutcome::kAccepted : NoticeOutcome::kRefused,
        name + (a.answer.accepted ? " accepted, in force" : " refused: " + a.answer.message));
    parameterAwaits_.erase(it);
    break;
  }
  if (a.node == "servo" &&
      (old == answers_.end() || old->second.effectiveYaml != a.answer.effectiveYaml)) {
    servoFields_ = servoFields(a.answer.effectiveYaml);  // read once, not on every page poll
  }
  answers_[a.node] = std::move(a.answer);
}

void RoverView::deliverHeadStatus(const transport::HeadStatusReport& r, double now) {
  const auto near = [](double a, double b) { return std::abs(a - b) < 1e-6; };
  for (auto it = headAwaits_.begin(); it != headAwaits_.end();) {
    const transport::HeadStatusReport& b = it->before;
    // Its targets in force first: a later command's rejection must not refuse this one.
    if (r.accepted > b.accepted && r.mode == transport::HeadMode::kPosition &&
        near(r.targetPan, it->pan) && near(r.targetTilt, it->tilt)) {
      notices_.update(it->notice, now, NoticeOutcome::kAccepted,
                      it->label + ": accepted by the pan-tilt");
    } else if (r.rejected > b.rejected) {
      notices_.update(it->notice, now, NoticeOutcome::kRefused,
                      it->label + ": refused by the pan-tilt: " + r.lastRejection);
    } else if (r.dropped > b.dropped) {
      notices_.update(it->notice, now, NoticeOutcome::kRefused,
                      it->label + ": dropped by the pan-tilt (late, duplicate or out of order)");
    } else {
      ++it;
      continue;
    }
    it = headAwaits_.erase(it);
  }
}

void RoverView::deliverTruth(const transport::SimTruth& t) {
  if (t.time - lastTrajectoryT_ >= 0.5) {
    lastTrajectoryT_ = t.time;
    append(trajectory_,
           {{"t", num(t.time)}, {"x", num(t.x)}, {"y", num(t.y)}, {"yaw", num(t.yaw)}});
  }
  truth_ = t;
}

json RoverView::truthJson() const {
  if (!truth_) return nullptr;
  const transport::SimTruth& t = *truth_;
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

json RoverView::toJson(double since) const {
  json s;
  s["image"] = {{"seq", imageSeq_},
                {"stamp", num(image_.stamp)},
                {"width", image_.width},
                {"height", image_.height}};
  s["status"] = status_ ? statusJson(*status_) : json();
  if (head_) {
    s["head"] = {{"pan_deg", head_->pan / kRadPerDeg}, {"tilt_deg", head_->tilt / kRadPerDeg}};
  } else {
    s["head"] = nullptr;
  }
  s["history"] = tail(history_, since);
  s["trajectory"] = tail(trajectory_, since);
  s["truth"] = truthJson();
  // The page's truth has no ground distance (GET /api/truth has).
  if (s["truth"].is_object()) s["truth"].erase("ground_distance");
  json params = json::object();
  for (const auto& [node, a] : answers_) {
    params[node] = {{"revision", a.revision},
                    {"accepted", a.accepted},
                    {"message", a.message},
                    {"yaml", a.effectiveYaml}};
    if (node == "servo") params[node]["fields"] = servoFields_;
  }
  s["parameters"] = params;
  s["designation"] = designation_;
  s["notices"] = notices_.toJson();
  json pano = json::array();
  for (std::size_t i = 0; i < panorama_.size(); ++i) {
    pano.push_back({{"index", i}, {"stamp", panorama_[i].stamp}, {"label", panorama_[i].label}});
  }
  s["panorama"] = pano;
  s["reports"] = reports_;
  s["log"] = log_.size() > 200 ? json(std::vector<json>(log_.end() - 200, log_.end())) : json(log_);
  return s;
}

std::optional<TemplateWindow> RoverView::templateWindow() const {
  if (!status_ || !status_->tracking || image_.jpeg.empty()) return std::nullopt;
  TemplateWindow w;
  w.jpeg = image_.jpeg;
  w.u = status_->u;
  w.v = status_->v;
  {
    const json& f = servoFields_;
    // The template is in the tracker's subsampled image: scale it to the full image.
    if (f.contains("template_size") && f["template_size"].size() == 2) {
      double sx = 1.0, sy = 1.0;
      if (f.contains("subsample") && f["subsample"].is_array() && f["subsample"].size() == 2) {
        sx = image_.width / f["subsample"][0].get<double>();
        sy = image_.height / f["subsample"][1].get<double>();
      }
      w.width = static_cast<int>(std::lround(f["template_size"][0].get<double>() * sx));
      w.height = static_cast<int>(std::lround(f["template_size"][1].get<double>() * sy));
    }
  }
  return w;
}

json RoverView::servoFields(const std::string& yaml) {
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

}  // namespace vsr::console
