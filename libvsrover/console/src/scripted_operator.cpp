// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/console/scripted_operator.h"

#include <cmath>
#include <numbers>
#include <thread>

#include "vsrover/core/error.h"

namespace vsr::console {
namespace {

using nlohmann::json;
using SteadyClock = std::chrono::steady_clock;

void sleepFor(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

}  // namespace

void ScriptedOperatorOptions::validate() const {
  if (pansDeg.empty()) throw InvalidArgument("scripted operator: no panorama pan angles");
  for (const double p : pansDeg) {
    if (!std::isfinite(p)) {
      throw InvalidArgument("scripted operator: panorama pan " + std::to_string(p) +
                            " deg is not a number");
    }
  }
  if (!std::isfinite(tiltDeg)) {
    throw InvalidArgument("scripted operator: panorama tilt " + std::to_string(tiltDeg) +
                          " deg is not a number");
  }
  if (!(rowEvery >= 0.0)) {
    throw InvalidArgument("scripted operator: row interval " + std::to_string(rowEvery) +
                          " s must be >= 0");
  }
}

std::vector<TableRow> traverseTable(const json& trajectory, double x0, double y0, double rowEvery) {
  const json& ts = trajectory["t"];
  std::vector<TableRow> rows;
  double next = ts.empty() ? 0.0 : ts[0].get<double>();
  double dist = 0.0, px = x0, py = y0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double t = ts[i].get<double>(), x = trajectory["x"][i].get<double>(),
                 y = trajectory["y"][i].get<double>(), yaw = trajectory["yaw"][i].get<double>();
    dist += std::hypot(x - px, y - py);
    px = x;
    py = y;
    if (t + 1e-9 >= next || i + 1 == ts.size()) {
      rows.push_back(
          {(t - ts[0].get<double>()) / 60.0, x, y, yaw * 180.0 / std::numbers::pi, dist});
      next = t + rowEvery;
    }
  }
  return rows;
}

bool ScriptedRun::arrived() const {
  return report.find("outcome: arrived") != std::string::npos;
}

json ScriptedRun::toJson() const {
  json rows = json::array();
  for (const TableRow& r : table) rows.push_back({r.minutes, r.x, r.y, r.headingDeg, r.distance});
  json logJson = json::array();
  for (const LogLine& l : log) {
    logJson.push_back(
        {{"t", std::isfinite(l.t) ? json(l.t) : json()}, {"source", l.source}, {"text", l.text}});
  }
  return {{"uplink_delay_s", link.uplink},
          {"downlink_delay_s", link.downlink},
          {"sequence_uploaded_at_s", uploadedAt},
          {"report_received_at_s", reportAt},
          {"command_cycle_s", commandCycle()},
          {"wall_time_s", wallTime},
          {"distance_driven_m", distanceDriven ? json(*distanceDriven) : json()},
          {"final_state", finalState ? json(*finalState) : json()},
          {"panorama_images", panoramaImages},
          {"report", report},
          {"table_columns", {"time_min", "x_m", "y_m", "heading_deg", "distance_m"}},
          {"table", rows},
          {"log", logJson}};
}

ScriptedOperator::ScriptedOperator(Console& console, const LinkOptions& link,
                                   const ScriptedOperatorOptions& options)
    : console_(console), link_(link), options_(options) {
  options_.validate();
  wall0_ = SteadyClock::now();
}

bool ScriptedOperator::waitForFirstFrame(const std::function<bool()>& abandon) {
  for (;;) {
    if (abandon()) return false;
    const json st = console_.state(1e300);
    if (st["image"]["seq"].get<std::uint64_t>() > 0 && !console_.truth().is_null() &&
        !st["status"].is_null() &&
        st["image"]["stamp"].get<double>() >= st["status"]["time"].get<double>()) {
      frameState_ = st;
      frameTruth_ = console_.truth();
      return true;
    }
    sleepFor(0.05);
  }
}

bool ScriptedOperator::targetInFrame() const {
  return frameTruth_.is_object() && frameTruth_["target_in_image"].get<bool>();
}

CommandReceipt ScriptedOperator::upload() {
  if (frameState_.is_null()) throw Exception("scripted operator: no frame to click on yet");
  const double stamp = frameState_["image"]["stamp"].get<double>();
  const double u = frameTruth_["target_u"].get<double>(), v = frameTruth_["target_v"].get<double>();
  uploadedAt_ = console_.now();
  return console_.uploadSequence(u, v, stamp, 0.0, options_.pansDeg, options_.tiltDeg);
}

bool ScriptedOperator::waitForReport(const std::function<bool()>& abandon) {
  for (;;) {
    if (abandon()) return false;
    if (!console_.state(1e300)["reports"].empty()) break;
    sleepFor(0.1);
  }
  reportAt_ = console_.now();
  wallTime_ = std::chrono::duration<double>(SteadyClock::now() - wall0_).count();
  finalState_ = console_.state(-1e300);
  return true;
}

ScriptedRun ScriptedOperator::result() const {
  if (finalState_.is_null()) {
    throw Exception("scripted operator: no result before the report came down");
  }
  const json& full = finalState_;
  const double x0 = frameTruth_["x"].get<double>(), y0 = frameTruth_["y"].get<double>();
  ScriptedRun run;
  run.link = link_;
  run.uploadedAt = uploadedAt_;
  run.reportAt = reportAt_;
  run.wallTime = wallTime_;
  if (!full["truth"].is_null()) {
    run.distanceDriven =
        full["truth"]["odometer"].get<double>() - frameTruth_["odometer"].get<double>();
  }
  if (!full["status"].is_null()) run.finalState = full["status"]["state"].get<std::string>();
  run.panoramaImages = full["panorama"].size();
  run.report = full["reports"].back().get<std::string>();
  const json& trajectory = full["trajectory"];
  run.table = traverseTable(trajectory, x0, y0, options_.rowEvery);
  for (std::size_t i = 0; i < trajectory["t"].size(); ++i) {
    run.xs.push_back(trajectory["x"][i].get<double>());
    run.ys.push_back(trajectory["y"][i].get<double>());
  }
  for (const json& l : full["log"]) {
    run.log.push_back(LogLine{l["t"].is_null() ? std::nan("") : l["t"].get<double>(),
                              l["source"].get<std::string>(), l["text"].get<std::string>()});
  }
  return run;
}

}  // namespace vsr::console
