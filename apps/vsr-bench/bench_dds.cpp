// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench dds: latency across processes on the loopback interface.
//
//  - dds/command_latency: a Twist written here reaches vsr-drive (a separate process, kinematic
//    backend) and is applied; the drive measures the time from the sample's source timestamp to
//    its application and reports it in DriveState.command_latency (one way, same clock). The
//    notes add the round trip (write here -> the drive's state about it back here) as a check.
//  - dds/image_latency_640x480: vsr-camera (a separate process) replays 640x480 mono8 pairs at
//    50 Hz; the time from the later image's source timestamp to the pair being ready here.
//  - dds/loop_rate: the whole loop on the default scenario (ledge_8m, the paper's 8.5 m) to
//    arrival, twice in the same run: across processes (vsr-launch: vsr-world --lockstep,
//    vsr-drive, vsr-pantilt, vsr-camera, vsr-servo) and in one process (`vsr-sim run`, the same
//    controller on the simulator directly), with the same calibration. Each reports control
//    cycles per wall-clock second from the designation to the end; the ratio across / in
//    process is what the processes and DDS cost the loop.
//
// Each benchmark starts its processes (posix_spawn, a random domain, its own namespace) and ends
// them by pid. Iteration times are the measured latencies (manual time); median and p99 are
// counters. The goals are ratios to the system's own periods: p99 command latency against the
// drive's 0.3 s command deadline, p99 image latency against a 10 Hz frame period.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <benchmark/benchmark.h>

#include "bench.h"

#include "vsrover/core/data_path.h"
#include "vsrover/transport/camera.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/topics.h"

namespace vsr::bench {
namespace {

namespace fs = std::filesystem;
namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

constexpr double kCommandDeadline = 0.3;  // vsr-drive's default command timeout
constexpr double kFramePeriod = 0.1;      // a 10 Hz camera
// The loop across processes keeps at least this fraction of the in-process loop's rate.
constexpr double kLoopRatioGoal = 0.5;

int domainId() {
  static const int id = [] {
    std::random_device rd;
    return 1 + static_cast<int>(rd() % 230U);
  }();
  return id;
}

std::string benchNamespace() {
  return "bench" + std::to_string(::getpid());
}

fs::path program(const char* name) {
  const fs::path dir = tr::executableDir();
  for (const fs::path& p : {dir / name, dir / ".." / name / name}) {
    if (fs::exists(p)) return p;
  }
  throw std::runtime_error(std::string(name) + " not found next to vsr-bench (" + dir.string() +
                           ")");
}

tr::Subprocess spawn(const char* name, std::vector<std::string> args) {
  args.insert(args.end(), {"--domain", std::to_string(domainId()), "--namespace", benchNamespace(),
                           "--log-level", "warn"});
  tr::SpawnOptions o;
  o.args = std::move(args);
  o.unsetEnv = {"CYCLONEDDS_URI"};
  return tr::Subprocess::spawn(program(name), o);
}

tr::DomainOptions domain() {
  ::unsetenv("CYCLONEDDS_URI");
  tr::DomainOptions o;
  o.domainId = domainId();
  return o;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// Every measurement of every repetition, for the notes and the goals (pooled, not the fastest
// repetition's).
std::vector<double>& pool(const std::string& bench) {
  static std::map<std::string, std::vector<double>> pools;
  return pools[bench];
}

void summarise(benchmark::State& state, const char* bench, const std::vector<double>& seconds) {
  auto& all = pool(bench);
  all.insert(all.end(), seconds.begin(), seconds.end());
  state.counters["median_us"] = percentile(seconds, 0.5) * 1e6;
  state.counters["p99_us"] = percentile(seconds, 0.99) * 1e6;
  state.counters["max_us"] = percentile(seconds, 1.0) * 1e6;
}

void commandLatency(benchmark::State& state) {
  tr::Participant p(domain());
  tr::Subprocess drive = spawn("vsr-drive", {});
  tr::Topic<tr::TwistMsg> cmdTopic(p, tr::topicName(benchNamespace(), tr::topic::kCmdVel));
  tr::Writer<tr::TwistMsg> writer(p, cmdTopic, tr::commandWriterQos(kCommandDeadline));
  tr::Topic<tr::DriveStateMsg> stateTopic(p,
                                          tr::topicName(benchNamespace(), tr::topic::kDriveState));
  tr::Reader<tr::DriveStateMsg> reader(p, stateTopic, tr::stateQos(100));
  tr::WaitSet ws(p);
  ws.attach(reader.dataCondition());
  if (!writer.waitForReaders(1, 10.0)) {
    state.SkipWithError("vsr-drive did not match the command writer");
    return;
  }
  std::vector<double> latencies;
  std::uint32_t accepted = 0;
  // Warm up: until the drive's reader knows this writer too, a sample waits for a retransmit.
  {
    tr::TwistMsg t{};
    t.linear.x = 0.09;
    const auto start = Clock::now();
    while (accepted == 0 && Clock::now() - start < std::chrono::seconds(5)) {
      writer.write(t);
      ws.wait(0.05);
      reader.take([&](const tr::DriveStateMsg& m, const tr::SampleMeta&) {
        accepted = m.commands_accepted;
      });
    }
  }
  int i = 0;
  for (auto _ : state) {
    tr::TwistMsg t{};
    t.linear.x = 0.001 * (1 + (i++ % 80));  // distinct from the previous command
    const auto start = Clock::now();
    writer.write(t);
    double latency = -1.0;
    while (latency < 0.0 && Clock::now() - start < std::chrono::seconds(2)) {
      ws.wait(0.1);
      reader.take([&](const tr::DriveStateMsg& m, const tr::SampleMeta&) {
        if (m.commands_accepted > accepted && m.commanded_v == t.linear.x) {
          accepted = m.commands_accepted;
          latency = m.command_latency;
        }
      });
    }
    if (latency < 0.0) {
      state.SkipWithError("a command was not applied within 2 s");
      break;
    }
    // Round trip for comparison: the write here to the drive's state about it arriving here.
    pool("dds/command_round_trip")
        .push_back(std::chrono::duration<double>(Clock::now() - start).count());
    latencies.push_back(latency);
    state.SetIterationTime(latency);
  }
  summarise(state, "dds/command_latency", latencies);
  drive.terminate();
}

fs::path writeFrames() {
  const fs::path dir = fs::temp_directory_path() / ("vsr_bench_dds_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  cv::Mat noise(480, 660, CV_32F);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 2.0);
  cv::Mat img;
  smooth.convertTo(img, CV_8U, 60.0, 128.0);
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "b%02d", k);
    cv::imwrite((dir / (std::string(name) + "_left.png")).string(), img(cv::Rect(k, 0, 640, 480)));
    cv::imwrite((dir / (std::string(name) + "_right.png")).string(),
                img(cv::Rect(k + 12, 0, 640, 480)));
  }
  return dir;
}

void imageLatency(benchmark::State& state) {
  const fs::path frames = writeFrames();
  tr::Participant p(domain());
  tr::DdsStereoCamera camera(p, tr::DdsStereoCameraOptions{benchNamespace()});
  tr::Subprocess server = spawn(
      "vsr-camera", {"--backend", "files", "--dir", frames.string(), "--rate", "50", "--loop"});
  if (!camera.waitForServer(10.0)) {
    state.SkipWithError("vsr-camera did not start");
    return;
  }
  robot::StereoFrame f;
  camera.grab(f, 2.0);  // the first pair may have been in flight before matching
  std::vector<double> latencies;
  for (auto _ : state) {
    if (!camera.grab(f, 2.0)) {
      state.SkipWithError("no frame within 2 s");
      break;
    }
    const double l = camera.lastTiming().transportLatency;
    latencies.push_back(l);
    state.SetIterationTime(l);
  }
  summarise(state, "dds/image_latency_640x480", latencies);
  state.counters["width"] = f.left.width();
  state.counters["height"] = f.left.height();
  server.terminate();
  std::error_code ec;
  fs::remove_all(frames, ec);
}

// The summary.json of a finished run; throws naming the program and its log when it failed.
nlohmann::json runToSummary(const char* name, std::vector<std::string> args, const fs::path& out,
                            bool dds) {
  fs::create_directories(out);
  if (dds) {
    args.insert(args.end(), {"--domain", std::to_string(domainId()), "--namespace",
                             benchNamespace() + "loop", "--log-level", "warn"});
  }
  tr::SpawnOptions o;
  o.args = std::move(args);
  o.unsetEnv = {"CYCLONEDDS_URI"};
  o.stdoutFile = out / (std::string(name) + ".stdout");
  o.stderrFile = out / (std::string(name) + ".stderr");
  tr::Subprocess p = tr::Subprocess::spawn(program(name), o);
  const std::optional<int> code = p.wait(900.0);
  if (!code) {
    p.terminate(5.0);
    throw std::runtime_error(std::string(name) + " did not finish in 900 s (log " +
                             o.stderrFile.string() + ")");
  }
  std::ifstream in(out / "summary.json");
  if (*code != 0 || !in) {
    throw std::runtime_error(std::string(name) + " exited with code " + std::to_string(*code) +
                             " (log " + o.stderrFile.string() + ")");
  }
  return nlohmann::json::parse(in);
}

struct LoopRun {
  double rate = 0.0;  // control cycles per wall-clock second
  double wall = 0.0;
  long cycles = 0;
  bool reached = false;
};

std::map<std::string, std::vector<LoopRun>>& loopRuns() {
  static std::map<std::string, std::vector<LoopRun>> runs;
  return runs;
}

void loopRate(benchmark::State& state) {
  const fs::path scenario = DataPath::standard().find("scenarios/ledge_8m.yaml");
  const fs::path dir = fs::temp_directory_path() / ("vsr_bench_loop_" + std::to_string(::getpid()));
  int k = 0;
  for (auto _ : state) {
    const fs::path across = dir / ("launch_" + std::to_string(k));
    const fs::path inProcess = dir / ("sim_" + std::to_string(k));
    ++k;
    try {
      // Across processes first: vsr-launch calibrates the cameras (outside its timing) and the
      // in-process run takes that calibration, so neither run's rate includes calibrating.
      const nlohmann::json a = runToSummary(
          "vsr-launch", {scenario.string(), "-o", across.string(), "-q", "--timeout", "800"},
          across, true);
      const nlohmann::json b =
          runToSummary("vsr-sim",
                       {"run", scenario.string(), "--calib", (across / "calibration.yaml").string(),
                        "-o", inProcess.string(), "--no-plots", "-q"},
                       inProcess, false);
      LoopRun ra{a.at("loop_rate_hz").get<double>(), a.at("wall_time_s").get<double>(),
                 a.at("cycles").get<long>(), a.at("reached").get<bool>()};
      const double wallB = b.at("wall_time_s").get<double>();
      const long cyclesB = b.at("cycles").get<long>();
      LoopRun rb{wallB > 0.0 ? static_cast<double>(cyclesB) / wallB : 0.0, wallB, cyclesB,
                 b.at("reached").get<bool>()};
      loopRuns()["across"].push_back(ra);
      loopRuns()["in_process"].push_back(rb);
      state.SetIterationTime(ra.wall);
      state.counters["across_hz"] = ra.rate;
      state.counters["in_process_hz"] = rb.rate;
      state.counters["ratio"] = rb.rate > 0.0 ? ra.rate / rb.rate : 0.0;
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

double loopRatio() {
  const auto& r = loopRuns();
  if (!r.count("across") || r.at("across").empty())
    throw std::out_of_range("dds/loop_rate did not run");
  double a = 0.0, b = 0.0;
  for (const LoopRun& x : r.at("across")) a += static_cast<double>(x.cycles) / x.wall;
  for (const LoopRun& x : r.at("in_process")) b += static_cast<double>(x.cycles) / x.wall;
  return b > 0.0 ? a / b : 0.0;
}

Ratio p99Ratio(std::string name, std::string bench, double period) {
  return Ratio{std::move(name),
               [bench, period](const Results& r) {
                 (void)r;
                 if (pool(bench).empty()) throw std::out_of_range(bench + " did not run");
                 return percentile(pool(bench), 0.99) / period;
               },
               0.05, true, "x"};
}

std::vector<std::string> notes() {
  std::vector<std::string> out;
  for (const char* b :
       {"dds/command_latency", "dds/command_round_trip", "dds/image_latency_640x480"}) {
    const auto& v = pool(b);
    if (v.empty()) continue;
    char line[200];
    std::snprintf(
        line, sizeof line, "%s: median %.1f us, p99 %.1f us, max %.1f us over %zu samples", b,
        percentile(v, 0.5) * 1e6, percentile(v, 0.99) * 1e6, percentile(v, 1.0) * 1e6, v.size());
    out.emplace_back(line);
  }
  if (loopRuns().count("across")) {
    for (std::size_t i = 0; i < loopRuns()["across"].size(); ++i) {
      const LoopRun& a = loopRuns()["across"][i];
      const LoopRun& b = loopRuns()["in_process"][i];
      char line[300];
      std::snprintf(line, sizeof line,
                    "dds/loop_rate (ledge_8m to arrival): across processes %.1f cycles/s (%ld in "
                    "%.1f s, %s), in one process %.1f cycles/s (%ld in %.1f s, %s)",
                    a.rate, a.cycles, a.wall, a.reached ? "reached" : "NOT reached", b.rate,
                    b.cycles, b.wall, b.reached ? "reached" : "NOT reached");
      out.emplace_back(line);
    }
  }
  return out;
}

const bool registered =
    addSubcommand({"dds",
                   "command latency commander -> vsr-drive, image latency vsr-camera -> client "
                   "(640x480), the loop's rate across processes against vsr-sim run; loopback",
                   [] {
                     benchmark::RegisterBenchmark("dds/command_latency", commandLatency)
                         ->UseManualTime()
                         ->Iterations(300)
                         ->Unit(benchmark::kMicrosecond);
                     benchmark::RegisterBenchmark("dds/image_latency_640x480", imageLatency)
                         ->UseManualTime()
                         ->Iterations(100)
                         ->Unit(benchmark::kMicrosecond);
                     // Two whole traverses (about a minute): once per run, not per repetition.
                     benchmark::RegisterBenchmark("dds/loop_rate", loopRate)
                         ->UseManualTime()
                         ->Iterations(1)
                         ->Repetitions(1)
                         ->Unit(benchmark::kSecond);
                   },
                   {p99Ratio("command latency p99 / command deadline (0.3 s)",
                             "dds/command_latency", kCommandDeadline),
                    p99Ratio("image latency p99 / frame period (0.1 s)",
                             "dds/image_latency_640x480", kFramePeriod),
                    Ratio{"loop rate across processes / in one process (vsr-sim run)",
                          [](const Results&) { return loopRatio(); }, kLoopRatioGoal, false, "x"}},
                   notes});

}  // namespace
}  // namespace vsr::bench
