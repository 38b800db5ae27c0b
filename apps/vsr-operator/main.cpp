// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-operator: the operator console, a web page served on 127.0.0.1 that talks to the rover
// over DDS through a link with configurable delays (vsrover/console/console.h). This file is
// the command line, the page's files, and the output of a scripted run; the HTTP API onto the
// console, its body limit and its error answers are http_api.h's.
//
//   vsr-operator [--launch SCENARIO.yaml [--launch-out DIR] [--bin-dir DIR]] [--port N]
//                [--delay S | --uplink-delay S --downlink-delay S] [--image-rate HZ]
//                [--script sequence --out DIR [--pan-deg LIST] [--tilt-deg D]]
//                [--url-file FILE] [--max-body-bytes N] [--domain N] [--namespace NS]
//                [--log-level L]
//
// With --launch it starts the simulated rover first (vsr-launch SCENARIO --no-designate:
// vsr-world --lockstep, vsr-drive, vsr-pantilt, vsr-camera, vsr-servo on loopback) and ends it
// by pid when it stops. It prints the console's URL on stdout. --script sequence is a scripted
// operator for delayed runs (data/scenarios/table1_delayed.yaml; vsrover/console/
// scripted_operator.h): it waits for the first image to come down, uploads one command
// sequence (approach the scenario's target where the truth shows it in that image, a panorama,
// a report), waits for the report to come down, and writes OUT/table.csv, OUT/run.json and
// OUT/trajectory.png; no browser needed.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <random>
#include <thread>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <httplib.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "http_api.h"
#include "web_assets.h"

#include "vsrover/console/console.h"
#include "vsrover/console/scripted_operator.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/report/files.h"
#include "vsrover/report/plot.h"
#include "vsrover/transport/process.h"
#include "vsrover_app/cli.h"

namespace {

namespace fs = std::filesystem;
namespace tr = vsr::transport;
namespace con = vsr::console;
namespace op = vsr::operatorapp;
using nlohmann::json;

void sleepFor(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// The page's own files (GET /, /console.js, /console.css); the API is http_api.h's.
void pageRoutes(httplib::Server& svr) {
  for (const op::WebAsset& a : op::webAssets()) {
    const std::string path = a.path == "index.html" ? "/" : "/" + a.path;
    svr.Get(path, [a](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(std::string(reinterpret_cast<const char*>(a.data), a.size), a.type);
    });
  }
}

// The output of a scripted run: OUT/table.csv (the Table 1 columns), OUT/run.json,
// OUT/trajectory.png and a line on stdout.
void writeScriptedRun(const con::ScriptedRun& run, const fs::path& out) {
  std::ofstream csv(out / "table.csv");
  csv << "time_min,x_m,y_m,heading_deg,distance_m\n";
  for (const con::TableRow& r : run.table) {
    csv << vsr::formatFixed(r.minutes, 2) << "," << vsr::formatFixed(r.x, 2) << ","
        << vsr::formatFixed(r.y, 2) << "," << vsr::formatFixed(r.headingDeg, 1) << ","
        << vsr::formatFixed(r.distance, 2) << "\n";
  }
  const json record = run.toJson();
  vsr::report::writeTextFile(out / "run.json", record.dump(2) + "\n");
  if (!run.xs.empty()) {
    vsr::report::Plot plot("Delayed run: trajectory (ground truth, top down)");
    // The same scale on both axes as far as the plot's shape allows: a straight drive looks
    // straight, not like the wiggles of a centimetre-scale y axis.
    const auto [xlo, xhi] = std::minmax_element(run.xs.begin(), run.xs.end());
    const auto [ylo, yhi] = std::minmax_element(run.ys.begin(), run.ys.end());
    const double half = std::max({1.0, 0.3 * (*xhi - *xlo), 0.6 * (*yhi - *ylo)});
    const double yc = 0.5 * (*ylo + *yhi);
    plot.xlabel("x (m)").ylabel("y (m)").yrange(yc - half, yc + half).line("rover", run.xs, run.ys);
    plot.save(out / "trajectory.png");
  }
  std::cout << "delayed run: uplink " << run.link.uplink << " s, downlink " << run.link.downlink
            << " s; one command cycle (sequence up, report down) took "
            << vsr::formatFixed(run.commandCycle(), 1) << " s simulated, "
            << vsr::formatFixed(run.wallTime, 1) << " s wall; " << record["distance_driven_m"]
            << " m driven, final state " << record["final_state"] << ", " << run.panoramaImages
            << " panorama images\ntable: " << (out / "table.csv").string() << std::endl;
}

// The scripted operator of a delayed run (see the file comment); 1 when it was abandoned, the
// target was not in the first frame, or (check) the sequence did not arrive with every frame.
int runScript(con::Console& console, const con::LinkOptions& link,
              const con::ScriptedOperatorOptions& options, const fs::path& out, bool check,
              const std::function<bool()>& abandon) {
  fs::create_directories(out);
  con::ScriptedOperator op(console, link, options);
  spdlog::info("scripted operator: waiting for the first image to come down (downlink delay {} s)",
               link.downlink);
  if (!op.waitForFirstFrame(abandon)) return 1;
  if (!op.targetInFrame()) {
    spdlog::error("the scenario's target is not in the first image that came down");
    return 1;
  }
  spdlog::info("{}", op.upload().message);
  if (!op.waitForReport(abandon)) return 1;
  const con::ScriptedRun run = op.result();
  writeScriptedRun(run, out);
  if (check && (!run.arrived() || run.panoramaImages != options.pansDeg.size())) {
    spdlog::error("--check: the sequence did not arrive with all {} panorama frames (report: {})",
                  options.pansDeg.size(), run.report);
    return 1;
  }
  return 0;
}

// vsr-launch --no-designate for \p scenario: the simulated rover the console talks to. Its log
// goes to OUT/vsr-launch.log; \p maxDesignationAge < 0 leaves the servo's limit as it is.
struct RoverLaunch {
  std::string scenario, out, binDir, time, logLevel, ns;
  int domain = -1;
  double maxDesignationAge = -1.0;
};

tr::Subprocess startRover(const RoverLaunch& l, fs::path& log) {
  const fs::path out = l.out.empty() ? fs::path("vsr-operator-out") : fs::path(l.out);
  fs::create_directories(out);
  std::vector<std::string> args{l.scenario, "-o",   out.string(),  "--no-designate", "-q",
                                "--time",   l.time, "--log-level", l.logLevel};
  if (!l.ns.empty()) args.insert(args.end(), {"--namespace", l.ns});
  if (l.domain >= 0) args.insert(args.end(), {"--domain", std::to_string(l.domain)});
  if (!l.binDir.empty()) args.insert(args.end(), {"--bin-dir", l.binDir});
  if (l.maxDesignationAge >= 0.0)
    args.insert(args.end(), {"--max-designation-age", vsr::formatFixed(l.maxDesignationAge, 3)});
  tr::SpawnOptions so;
  so.args = args;
  log = out / "vsr-launch.log";
  so.stderrFile = log;
  so.stdoutFile = out / "vsr-launch.stdout";
  tr::Subprocess rover = tr::Subprocess::spawn(tr::findProgram(l.binDir, "vsr-launch"), so);
  spdlog::info("started vsr-launch (pid {}) for {}: log {}", rover.pid(), l.scenario, log.string());
  return rover;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The operator console: a web page on 127.0.0.1 that shows the rover's camera and "
      "telemetry and sends designations, drive, stop, head and parameter commands over "
      "DDS, through a link with configurable delays."};
  con::ConsoleOptions options;
  op::HttpOptions httpOptions;
  RoverLaunch launch;
  launch.time = "lockstep";
  int port = 0;
  std::string logLevel = "info";
  std::string urlFile, scriptName, scriptOut;
  double delay = -1.0;
  con::ScriptedOperatorOptions script;
  bool check = false;
  app.add_option("--launch", launch.scenario,
                 "start the simulated rover for this scenario first (vsr-launch --no-designate)");
  app.add_option("--launch-out", launch.out,
                 "vsr-launch's output folder (default vsr-operator-out)");
  app.add_option("--bin-dir", launch.binDir,
                 "folder of the programs (default: next to vsr-operator)");
  app.add_option("--time", launch.time, "with --launch: lockstep (default) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--port", port, "HTTP port on 127.0.0.1 (default 0: a free one)");
  app.add_option("--url-file", urlFile, "write the console's URL to this file too");
  app.add_option("--max-body-bytes", httpOptions.maxBodyBytes,
                 "largest HTTP request body the console reads (bytes, 1024 .. 16777216; "
                 "default 65536); a larger one is refused with 413");
  app.add_option("--delay", delay, "uplink and downlink delay, simulated seconds (e.g. 360)");
  app.add_option("--uplink-delay", options.link.uplink, "operator -> rover delay (simulated s)");
  app.add_option("--downlink-delay", options.link.downlink,
                 "rover -> operator delay (simulated s)");
  app.add_option("--image-rate", options.imageRate,
                 "camera frames sent down per simulated second (default 5)");
  app.add_option("--max-designation-age", launch.maxDesignationAge,
                 "with --launch: vsr-servo's limit on a designation's age (default: twice the "
                 "round-trip delay + 60 s when delayed, else vsr-servo's 5 s)");
  app.add_option("--script", scriptName,
                 "sequence: a scripted operator for delayed runs (no browser)")
      ->check(CLI::IsMember({"sequence"}));
  app.add_option("--out", scriptOut,
                 "--script's output folder (table.csv, run.json, trajectory.png)");
  app.add_option("--pan-deg", script.pansDeg, "--script: panorama pan angles (deg)");
  app.add_option("--tilt-deg", script.tiltDeg, "--script: panorama tilt (deg)");
  app.add_flag("--check", check,
               "--script: exit 1 unless the rover arrived and every panorama frame came down");
  app.add_option("--row-every", script.rowEvery,
                 "--script: simulated seconds between table rows (default 60)");
  bool isolate = false;
  app.add_flag("--isolate", isolate,
               "with --launch: a random DDS domain and a namespace of this process's own (tests)");
  app.add_option("--domain", launch.domain, "DDS domain id (default: ROS_DOMAIN_ID or 0)");
  app.add_option("--namespace", options.ns, "the rover's ROS 2 namespace (default: none)");
  app.add_option("--log-level", logLevel, "log level (default info)");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-operator", [&]() -> int {
    auto logger = spdlog::stderr_color_mt("vsr-operator");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
    spdlog::set_level(spdlog::level::from_str(logLevel));
    tr::installStopSignals();
    if (delay >= 0.0) options.link.uplink = options.link.downlink = delay;
    if (isolate) {
      std::random_device rd;
      launch.domain = 1 + static_cast<int>(rd() % 230U);
      options.ns = (options.ns.empty() ? "op" : options.ns + "/op") + std::to_string(::getpid());
      spdlog::info("isolated: domain {}, namespace '{}'", launch.domain, options.ns);
    }
    options.validate();
    httpOptions.validate();
    if (port < 0 || port > 65535)
      throw vsr::InvalidArgument("--port " + std::to_string(port) + " is outside 0 .. 65535");
    if (!scriptName.empty()) {
      if (scriptOut.empty()) throw vsr::InvalidArgument("--script needs --out DIR");
      script.validate();
    }

    std::optional<tr::Subprocess> rover;
    fs::path roverLog;
    if (!launch.scenario.empty()) {
      launch.logLevel = logLevel;
      launch.ns = options.ns;
      if (launch.maxDesignationAge < 0.0)
        launch.maxDesignationAge = options.link.designationAgeLimit();
      rover = startRover(launch, roverLog);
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
    dom.domainId = launch.domain;
    tr::Participant participant(dom);
    con::Console console(participant, options);

    httplib::Server svr;
    op::addApiRoutes(svr, console, httpOptions);
    pageRoutes(svr);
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
      code = runScript(console, options.link, script, scriptOut, check,
                       [&] { return tr::stopRequested() || roverFailed(); });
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
