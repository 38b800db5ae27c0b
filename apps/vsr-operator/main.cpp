// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-operator: the operator console, a web page served on 127.0.0.1 that talks to the rover
// over DDS (console.h), through a link with configurable delays (link.h).
//
//   vsr-operator [--launch SCENARIO.yaml [--launch-out DIR] [--bin-dir DIR]] [--port N]
//                [--delay S | --uplink-delay S --downlink-delay S] [--image-rate HZ]
//                [--script sequence --out DIR [--pan-deg LIST] [--tilt-deg D]]
//                [--url-file FILE] [--domain N] [--namespace NS] [--log-level L]
//
// With --launch it starts the simulated rover first (vsr-launch SCENARIO --no-designate:
// vsr-world --lockstep, vsr-drive, vsr-pantilt, vsr-camera, vsr-servo on loopback) and ends it
// by pid when it stops. It prints the console's URL on stdout. --script sequence is a scripted
// operator for delayed runs (data/scenarios/table1_delayed.yaml): it waits for the first image
// to come down, uploads one command sequence (approach the scenario's target where the truth
// shows it in that image, a panorama, a report), waits for the report to come down, and
// writes OUT/table.csv, OUT/run.json and OUT/trajectory.png; no browser needed.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <httplib.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "console.h"
#include "web_assets.h"

#include "vsrover/core/error.h"
#include "vsrover/report/files.h"
#include "vsrover/report/plot.h"
#include "vsrover/transport/process.h"
#include "vsrover_app/cli.h"

namespace {

namespace fs = std::filesystem;
namespace tr = vsr::transport;
namespace op = vsr::operatorapp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
void sleepFor(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

void sendJson(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(j.dump(), "application/json");
}

json body(const httplib::Request& req) {
  if (req.body.empty()) return json::object();
  return json::parse(req.body);
}

double field(const json& j, const char* key, double fallback = std::nan("")) {
  if (!j.contains(key) || j[key].is_null()) return fallback;
  return j[key].get<double>();
}

void routes(httplib::Server& svr, op::Console& console) {
  for (const op::WebAsset& a : op::webAssets()) {
    const std::string path = a.path == "index.html" ? "/" : "/" + a.path;
    svr.Get(path, [a](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(std::string(reinterpret_cast<const char*>(a.data), a.size), a.type);
    });
  }
  svr.Get("/api/state", [&](const httplib::Request& req, httplib::Response& res) {
    const double from = req.has_param("since") ? std::stod(req.get_param_value("since")) : -1e300;
    sendJson(res, console.state(from));
  });
  svr.Get("/api/truth",
          [&](const httplib::Request&, httplib::Response& res) { sendJson(res, console.truth()); });
  auto jpeg = [](httplib::Response& res, const std::string& data) {
    res.set_header("Cache-Control", "no-store");
    if (data.empty()) {
      res.status = 404;
      res.set_content("no image yet", "text/plain");
    } else {
      res.set_content(data, "image/jpeg");
    }
  };
  svr.Get("/api/image.jpg", [&, jpeg](const httplib::Request&, httplib::Response& res) {
    std::uint64_t seq = 0;
    double stamp = 0.0;
    const std::string data = console.imageJpeg(&seq, &stamp);
    res.set_header("X-Image-Seq", std::to_string(seq));
    res.set_header("X-Image-Stamp", fixed(stamp, 9));
    jpeg(res, data);
  });
  svr.Get("/api/template.jpg", [&, jpeg](const httplib::Request&, httplib::Response& res) {
    jpeg(res, console.templateJpeg());
  });
  svr.Get(R"(/api/panorama/(\d+)\.jpg)",
          [&, jpeg](const httplib::Request& req, httplib::Response& res) {
            jpeg(res, console.panoramaJpeg(static_cast<std::size_t>(std::stoul(req.matches[1]))));
          });
  auto post = [&](const char* path, std::function<op::CommandReceipt(const json&)> f) {
    svr.Post(path, [f](const httplib::Request& req, httplib::Response& res) {
      try {
        const op::CommandReceipt r = f(body(req));
        sendJson(res, r.toJson(), r.queued ? 200 : 409);
      } catch (const std::exception& e) {
        sendJson(res, {{"queued", false}, {"message", std::string("bad request: ") + e.what()}},
                 400);
      }
    });
  };
  post("/api/designate", [&](const json& j) {
    return console.designate(field(j, "u"), field(j, "v"), field(j, "stamp"),
                             j.value("approach", false), field(j, "stopping_distance", 0.0));
  });
  post("/api/approach", [&](const json&) { return console.approach(); });
  post("/api/stop", [&](const json&) { return console.stop(); });
  post("/api/estop", [&](const json&) { return console.emergencyStop(); });
  post("/api/estop/reset", [&](const json&) { return console.resetEmergencyStop(); });
  post("/api/look",
       [&](const json& j) { return console.lookAt(field(j, "pan_deg"), field(j, "tilt_deg")); });
  post("/api/parameters",
       [&](const json& j) { return console.setServoParameters(j.value("yaml", std::string())); });
  post("/api/sequence", [&](const json& j) {
    std::vector<double> pans = j.value("pan_deg", std::vector<double>{});
    return console.uploadSequence(field(j, "u"), field(j, "v"), field(j, "stamp"),
                                  field(j, "stopping_distance", 0.0), pans,
                                  field(j, "tilt_deg", 0.0));
  });
}

// The scripted operator of a delayed run (see the file comment).
struct Script {
  std::vector<double> pans{-60, -30, 0, 30, 60};
  double tilt = -10.0;
  fs::path out;
  double rowEvery = 60.0;  // simulated s between table rows
  bool check = false;      // exit 1 unless the rover arrived and every panorama frame came down
};

int runScript(op::Console& console, const Script& script, const std::function<bool()>& failed,
              double uplink, double downlink) {
  fs::create_directories(script.out);
  const auto wall0 = Clock::now();
  spdlog::info("scripted operator: waiting for the first image to come down (downlink delay {} s)",
               downlink);
  json st;
  for (;;) {
    if (tr::stopRequested() || failed()) return 1;
    st = console.state(1e300);
    // A frame taken while the servo was running (it refuses clicks on frames from before its
    // start): the first status that came down says when that was.
    if (st["image"]["seq"].get<std::uint64_t>() > 0 && !console.truth().is_null() &&
        !st["status"].is_null() &&
        st["image"]["stamp"].get<double>() >= st["status"]["time"].get<double>()) {
      break;
    }
    sleepFor(0.05);
  }
  const json truth = console.truth();
  if (!truth["target_in_image"].get<bool>()) {
    spdlog::error("the scenario's target is not in the first image that came down");
    return 1;
  }
  const double stamp = st["image"]["stamp"].get<double>();
  const double u = truth["target_u"].get<double>(), v = truth["target_v"].get<double>();
  const double t0 = console.now();
  const op::CommandReceipt r = console.uploadSequence(u, v, stamp, 0.0, script.pans, script.tilt);
  spdlog::info("{}", r.message);
  const double x0 = truth["x"].get<double>(), y0 = truth["y"].get<double>();
  const double odo0 = truth["odometer"].get<double>();
  for (;;) {
    if (tr::stopRequested() || failed()) return 1;
    st = console.state(1e300);
    if (!st["reports"].empty()) break;
    sleepFor(0.1);
  }
  const double t1 = console.now();
  const double wall = since(wall0);
  const json full = console.state(-1e300);
  const json& traj = full["trajectory"];
  // Table 1's columns: time, X, Y, heading, distance (from the start, as the rover moved).
  std::ofstream csv(script.out / "table.csv");
  csv << "time_min,x_m,y_m,heading_deg,distance_m\n";
  double next = traj["t"].empty() ? 0.0 : traj["t"][0].get<double>();
  double dist = 0.0, px = x0, py = y0;
  std::vector<double> xs, ys;
  json rows = json::array();
  for (std::size_t i = 0; i < traj["t"].size(); ++i) {
    const double t = traj["t"][i].get<double>(), x = traj["x"][i].get<double>(),
                 y = traj["y"][i].get<double>(), yaw = traj["yaw"][i].get<double>();
    dist += std::hypot(x - px, y - py);
    px = x;
    py = y;
    xs.push_back(x);
    ys.push_back(y);
    if (t + 1e-9 >= next || i + 1 == traj["t"].size()) {
      const double tmin = (t - traj["t"][0].get<double>()) / 60.0;
      csv << fixed(tmin, 2) << "," << fixed(x, 2) << "," << fixed(y, 2) << ","
          << fixed(yaw * 180.0 / std::numbers::pi, 1) << "," << fixed(dist, 2) << "\n";
      rows.push_back({tmin, x, y, yaw * 180.0 / std::numbers::pi, dist});
      next = t + script.rowEvery;
    }
  }
  json run = {
      {"uplink_delay_s", uplink},
      {"downlink_delay_s", downlink},
      {"sequence_uploaded_at_s", t0},
      {"report_received_at_s", t1},
      {"command_cycle_s", t1 - t0},
      {"wall_time_s", wall},
      {"distance_driven_m",
       full["truth"].is_null() ? json() : json(full["truth"]["odometer"].get<double>() - odo0)},
      {"final_state", full["status"].is_null() ? json() : full["status"]["state"]},
      {"panorama_images", full["panorama"].size()},
      {"report", full["reports"].back()},
      {"table_columns", {"time_min", "x_m", "y_m", "heading_deg", "distance_m"}},
      {"table", rows},
      {"log", full["log"]}};
  vsr::report::writeTextFile(script.out / "run.json", run.dump(2) + "\n");
  if (!xs.empty()) {
    vsr::report::Plot plot("Delayed run: trajectory (ground truth, top down)");
    // The same scale on both axes as far as the plot's shape allows: a straight drive looks
    // straight, not like the wiggles of a centimetre-scale y axis.
    const auto [xlo, xhi] = std::minmax_element(xs.begin(), xs.end());
    const auto [ylo, yhi] = std::minmax_element(ys.begin(), ys.end());
    const double half = std::max({1.0, 0.3 * (*xhi - *xlo), 0.6 * (*yhi - *ylo)});
    const double yc = 0.5 * (*ylo + *yhi);
    plot.xlabel("x (m)").ylabel("y (m)").yrange(yc - half, yc + half).line("rover", xs, ys);
    plot.save(script.out / "trajectory.png");
  }
  std::cout << "delayed run: uplink " << uplink << " s, downlink " << downlink
            << " s; one command cycle (sequence up, report down) took " << fixed(t1 - t0, 1)
            << " s simulated, " << fixed(wall, 1) << " s wall; " << run["distance_driven_m"]
            << " m driven, final state " << run["final_state"] << ", " << run["panorama_images"]
            << " panorama images\ntable: " << (script.out / "table.csv").string() << std::endl;
  if (script.check) {
    const std::string report = full["reports"].back().get<std::string>();
    const bool arrived = report.find("outcome: arrived") != std::string::npos;
    const bool allImages = full["panorama"].size() == script.pans.size();
    if (!arrived || !allImages) {
      spdlog::error("--check: the sequence did not arrive with all {} panorama frames (report: {})",
                    script.pans.size(), report);
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The operator console: a web page on 127.0.0.1 that shows the rover's camera and "
      "telemetry and sends designations, drive, stop, head and parameter commands over "
      "DDS, through a link with configurable delays."};
  op::ConsoleOptions options;
  int domain = -1;
  int port = 0;
  std::string logLevel = "info";
  std::string launch, launchOut, binDir, urlFile, scriptName, scriptOut;
  std::string time = "lockstep";
  double delay = -1.0;
  double maxDesignationAge = -1.0;
  Script script;
  app.add_option("--launch", launch,
                 "start the simulated rover for this scenario first (vsr-launch --no-designate)");
  app.add_option("--launch-out", launchOut,
                 "vsr-launch's output folder (default vsr-operator-out)");
  app.add_option("--bin-dir", binDir, "folder of the programs (default: next to vsr-operator)");
  app.add_option("--time", time, "with --launch: lockstep (default) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--port", port, "HTTP port on 127.0.0.1 (default 0: a free one)");
  app.add_option("--url-file", urlFile, "write the console's URL to this file too");
  app.add_option("--delay", delay, "uplink and downlink delay, simulated seconds (e.g. 360)");
  app.add_option("--uplink-delay", options.link.uplink, "operator -> rover delay (simulated s)");
  app.add_option("--downlink-delay", options.link.downlink,
                 "rover -> operator delay (simulated s)");
  app.add_option("--image-rate", options.imageRate,
                 "camera frames sent down per simulated second (default 5)");
  app.add_option("--max-designation-age", maxDesignationAge,
                 "with --launch: vsr-servo's limit on a designation's age (default: twice the "
                 "round-trip delay + 60 s when delayed, else vsr-servo's 5 s)");
  app.add_option("--script", scriptName,
                 "sequence: a scripted operator for delayed runs (no browser)")
      ->check(CLI::IsMember({"sequence"}));
  app.add_option("--out", scriptOut,
                 "--script's output folder (table.csv, run.json, trajectory.png)");
  app.add_option("--pan-deg", script.pans, "--script: panorama pan angles (deg)");
  app.add_option("--tilt-deg", script.tilt, "--script: panorama tilt (deg)");
  app.add_flag("--check", script.check,
               "--script: exit 1 unless the rover arrived and every panorama frame came down");
  app.add_option("--row-every", script.rowEvery,
                 "--script: simulated seconds between table rows (default 60)");
  bool isolate = false;
  app.add_flag("--isolate", isolate,
               "with --launch: a random DDS domain and a namespace of this process's own (tests)");
  app.add_option("--domain", domain, "DDS domain id (default: ROS_DOMAIN_ID or 0)");
  app.add_option("--namespace", options.ns, "the rover's ROS 2 namespace (default: none)");
  app.add_option("--log-level", logLevel, "log level (default info)");
  CLI11_PARSE(app, argc, argv);

  return vsr::app::runMain("vsr-operator", [&]() -> int {
    auto logger = spdlog::stderr_color_mt("vsr-operator");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
    spdlog::set_level(spdlog::level::from_str(logLevel));
    tr::installStopSignals();
    if (delay >= 0.0) options.link.uplink = options.link.downlink = delay;
    if (isolate) {
      std::random_device rd;
      domain = 1 + static_cast<int>(rd() % 230U);
      options.ns = (options.ns.empty() ? "op" : options.ns + "/op") + std::to_string(::getpid());
      spdlog::info("isolated: domain {}, namespace '{}'", domain, options.ns);
    }
    options.validate();
    if (port < 0 || port > 65535)
      throw vsr::InvalidArgument("--port " + std::to_string(port) + " is outside 0 .. 65535");
    if (!scriptName.empty() && scriptOut.empty())
      throw vsr::InvalidArgument("--script needs --out DIR");

    std::optional<tr::Subprocess> rover;
    fs::path roverLog;
    if (!launch.empty()) {
      const fs::path out = launchOut.empty() ? fs::path("vsr-operator-out") : fs::path(launchOut);
      fs::create_directories(out);
      std::vector<std::string> args{launch,   "-o", out.string(),  "--no-designate", "-q",
                                    "--time", time, "--log-level", logLevel};
      if (!options.ns.empty()) args.insert(args.end(), {"--namespace", options.ns});
      if (domain >= 0) args.insert(args.end(), {"--domain", std::to_string(domain)});
      if (!binDir.empty()) args.insert(args.end(), {"--bin-dir", binDir});
      const double roundTrip = options.link.uplink + options.link.downlink;
      if (maxDesignationAge < 0.0 && roundTrip > 0.0)
        maxDesignationAge = std::min(3600.0, 2.0 * roundTrip + 60.0);
      if (maxDesignationAge >= 0.0)
        args.insert(args.end(), {"--max-designation-age", fixed(maxDesignationAge, 3)});
      tr::SpawnOptions so;
      so.args = args;
      roverLog = out / "vsr-launch.log";
      so.stderrFile = roverLog;
      so.stdoutFile = out / "vsr-launch.stdout";
      rover = tr::Subprocess::spawn(tr::findProgram(binDir, "vsr-launch"), so);
      spdlog::info("started vsr-launch (pid {}) for {}: log {}", rover->pid(), launch,
                   roverLog.string());
    }
    auto roverFailed = [&] {
      if (rover && !rover->running()) {
        spdlog::error("vsr-launch (pid {}) ended with code {}: see {}", rover->pid(),
                      rover->exitCode().value_or(-1), roverLog.string());
        return true;
      }
      return false;
    };

    tr::DomainOptions dom;
    dom.domainId = domain;
    tr::Participant participant(dom);
    op::Console console(participant, options);

    httplib::Server svr;
    routes(svr, console);
    const int bound = port == 0 ? svr.bind_to_any_port("127.0.0.1")
                                : (svr.bind_to_port("127.0.0.1", port) ? port : -1);
    if (bound <= 0) throw vsr::IoError("cannot listen on 127.0.0.1:" + std::to_string(port));
    std::thread http([&] { svr.listen_after_bind(); });
    const std::string url = "http://127.0.0.1:" + std::to_string(bound) + "/";
    std::cout << "vsr-operator: console at " << url << std::endl;
    if (!urlFile.empty()) vsr::report::writeTextFile(urlFile, url + "\n");
    spdlog::info("console at {} (uplink delay {} s, downlink delay {} s)", url, options.link.uplink,
                 options.link.downlink);

    std::atomic<bool> done{false};
    int code = 0;
    std::thread poller([&] {
      while (!done) {
        try {
          console.poll();
        } catch (const std::exception& e) {
          spdlog::error("console: {}", e.what());
        }
        sleepFor(0.005);
      }
    });
    if (!scriptName.empty()) {
      Script s = script;
      s.out = scriptOut;
      code = runScript(console, s, roverFailed, options.link.uplink, options.link.downlink);
    } else {
      while (!tr::stopRequested()) {
        if (roverFailed()) {
          code = 1;
          break;
        }
        sleepFor(0.05);
      }
    }
    done = true;
    poller.join();
    svr.stop();
    http.join();
    if (rover && rover->running()) {
      const int rc = rover->terminate(30.0);
      spdlog::info("vsr-launch (pid {}) ended: exit code {}", rover->pid(), rc);
      if (rc != 0 && code == 0) code = 1;
    }
    return code;
  });
}
