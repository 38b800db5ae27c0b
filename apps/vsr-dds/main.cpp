// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-dds: talks to vsrover's DDS devices from the command line.
//
//   vsr-dds config                                  print the built-in loopback configuration
//   vsr-dds drive V W [--rate 10] [--for S] [--idle S | --linger S]
//                                                   publish Twist commands (m/s, rad/s); after
//                                                   --for: --idle keeps the writer S seconds
//                                                   without writing, --linger deletes the writer
//                                                   and keeps the participant S seconds
//   vsr-dds head (--pan P --tilt T | --pan-rate R --tilt-rate R) [--rate 10] [--for S]
//   vsr-dds echo drive|head|truth|camera [--count N] [--timeout S]
//                                                   print samples as JSON lines
//   vsr-dds param NODE YAML [--timeout S] [--linger S]
//                                                   set parameters of a process (drive, pantilt)
//   common: [--domain N] [--namespace NS]
#include <chrono>
#include <iostream>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "vsrover/transport/camera.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

namespace {

namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void sleepSeconds(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// Repeats \p send at \p rate Hz for \p seconds (0: until Ctrl-C).
void repeat(double rate, double seconds, const std::function<void()>& send) {
  const auto start = Clock::now();
  const double period = 1.0 / rate;
  auto next = start;
  while (!tr::stopRequested() && (seconds <= 0.0 || since(start) < seconds)) {
    send();
    next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
    std::this_thread::sleep_until(next);
  }
}

nlohmann::json toJson(const tr::DriveReport& r) {
  return {{"time", r.base.time},
          {"v", r.base.v},
          {"w", r.base.w},
          {"stopped", r.base.stopped},
          {"stop_reason", r.base.stopReason},
          {"odometer", r.base.odometer},
          {"commanded_v", r.commandedV},
          {"commanded_w", r.commandedW},
          {"command_latency", r.commandLatency},
          {"accepted", r.accepted},
          {"rejected", r.rejected},
          {"dropped", r.dropped},
          {"last_rejection", r.lastRejection}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Talks to vsrover's DDS devices: publish commands, echo topics, set parameters."};
  app.require_subcommand(1);
  app.fallthrough();  // --domain and --namespace may follow the subcommand
  vsr::transport::ProgramOptions common;
  vsr::app::addProgramOptions(app, common);
  common.logLevel = "warn";

  app.add_subcommand("config", "print the built-in loopback Cyclone DDS configuration");

  // Durations and waits: finite, up to a day (NaN or a negative time is a typo, not forever).
  const CLI::Validator kSeconds = vsr::app::finiteWithin(0.0, 86400.0);

  auto* drive = app.add_subcommand("drive", "publish geometry_msgs/Twist on cmd_vel");
  double v = 0.0, w = 0.0, rate = 10.0, duration = 0.0, linger = -1.0, idle = -1.0;
  drive->add_option("v", v, "forward speed (m/s)")->required();
  drive->add_option("w", w, "turn rate (rad/s)")->required();
  // A command stream beyond 1 kHz floods the drive; below 0.1 Hz the watchdog stops it anyway.
  drive->add_option("--rate", rate, "commands per second (default 10)")
      ->check(vsr::app::finiteWithin(0.1, 1000.0));
  drive->add_option("--for", duration, "seconds (default: until Ctrl-C)")->check(kSeconds);
  drive->add_option("--linger", linger, "after --for: delete the writer, stay S seconds")
      ->check(kSeconds);
  drive->add_option("--idle", idle, "after --for: keep the writer S seconds without writing")
      ->check(kSeconds);

  auto* head = app.add_subcommand("head", "publish sensor_msgs/JointState on head/command");
  std::optional<double> pan, tilt, panRate, tiltRate;
  head->add_option("--pan", pan, "pan angle (rad)");
  head->add_option("--tilt", tilt, "tilt angle (rad)");
  head->add_option("--pan-rate", panRate, "pan rate (rad/s)");
  head->add_option("--tilt-rate", tiltRate, "tilt rate (rad/s)");
  head->add_option("--rate", rate, "commands per second (default 10)")
      ->check(vsr::app::finiteWithin(0.1, 1000.0));
  head->add_option("--for", duration,
                   "seconds (default: one command for angles, until Ctrl-C for rates)")
      ->check(kSeconds);

  auto* echo = app.add_subcommand(
      "echo", "print samples of drive/state, head/joint_states, sim truth or camera frames");
  std::string what;
  int count = 0;
  double timeout = 0.0;
  echo->add_option("what", what, "drive, head, truth or camera")
      ->required()
      ->check(CLI::IsMember({"drive", "head", "truth", "camera"}));
  echo->add_option("--count", count, "stop after N samples (default: until Ctrl-C)");
  echo->add_option("--timeout", timeout, "stop after S seconds (default: none)")->check(kSeconds);

  auto* param =
      app.add_subcommand("param", "send a parameter set to a process and print its answer");
  std::string node, yaml;
  double paramTimeout = 5.0;
  double paramLinger = 0.0;
  param->add_option("node", node, "process: drive or pantilt")->required();
  param->add_option("yaml", yaml, "YAML, e.g. 'max_speed: 0.05'")->required();
  param->add_option("--timeout", paramTimeout, "seconds to wait for the answer (default 5)")
      ->check(kSeconds);
  param
      ->add_option("--linger", paramLinger,
                   "keep the set latched this many seconds after the answer")
      ->check(kSeconds);
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-dds", [&]() -> int {
    if (app.got_subcommand("config")) {
      std::cout << tr::loopbackConfig();
      return 0;
    }
    tr::DomainOptions domain;
    if (!vsr::transport::startProgram("vsr-dds", common, domain)) return 0;
    tr::Participant participant(domain);

    if (drive->parsed()) {
      auto client =
          std::make_unique<tr::DdsDriveBase>(participant, tr::DdsDriveBaseOptions{common.ns, 0.3});
      if (!client->waitForServer(10.0))
        throw tr::DdsError("no drive answers on namespace '" + common.ns + "'");
      std::cout << "commanding " << v << " m/s, " << w << " rad/s" << std::endl;
      repeat(rate, duration, [&] { client->command(v, w); });
      std::cout << "commands stopped" << std::endl;
      if (idle >= 0.0) {
        const auto start = Clock::now();
        while (!tr::stopRequested() && since(start) < idle) sleepSeconds(0.02);
      }
      if (linger >= 0.0) {
        client.reset();  // the writer goes, the participant stays
        std::cout << "writer deleted" << std::endl;
        const auto start = Clock::now();
        while (!tr::stopRequested() && since(start) < linger) sleepSeconds(0.02);
      }
      return 0;
    }
    if (head->parsed()) {
      const bool angles = pan || tilt;
      const bool rates = panRate || tiltRate;
      if (angles == rates)
        throw vsr::InvalidArgument("give --pan/--tilt or --pan-rate/--tilt-rate");
      tr::DdsPanTilt client(participant, tr::DdsPanTiltOptions{common.ns, 0.3});
      if (!client.waitForServer(10.0))
        throw tr::DdsError("no pan-tilt answers on namespace '" + common.ns + "'");
      const vsr::robot::HeadState s = client.state();
      auto send = [&] {
        if (angles) {
          client.commandAngles(pan.value_or(s.pan), tilt.value_or(s.tilt));
        } else {
          client.commandRates(panRate.value_or(0.0), tiltRate.value_or(0.0));
        }
      };
      if (angles && duration <= 0.0) {
        send();
        sleepSeconds(0.2);  // let the reliable sample arrive before the writer goes
      } else {
        repeat(rate, duration, send);
      }
      const auto st = client.status();
      if (st && !st->lastRejection.empty()) std::cout << "head: " << st->lastRejection << std::endl;
      return 0;
    }
    if (echo->parsed()) {
      const auto start = Clock::now();
      int printed = 0;
      auto done = [&] {
        return tr::stopRequested() || (count > 0 && printed >= count) ||
               (timeout > 0.0 && since(start) >= timeout);
      };
      if (what == "drive") {
        tr::Topic<tr::DriveStateMsg> t(participant,
                                       tr::topicName(common.ns, tr::topic::kDriveState));
        tr::Reader<tr::DriveStateMsg> r(participant, t, tr::stateQos());
        while (!done()) {
          r.take([&](const tr::DriveStateMsg& m, const tr::SampleMeta&) {
            std::cout << toJson(tr::toDriveReport(m)).dump() << std::endl;
            ++printed;
          });
          sleepSeconds(0.005);
        }
      } else if (what == "head") {
        tr::Topic<tr::JointStateMsg> t(participant,
                                       tr::topicName(common.ns, tr::topic::kHeadJointStates));
        tr::Reader<tr::JointStateMsg> r(participant, t, tr::stateQos());
        while (!done()) {
          r.take([&](const tr::JointStateMsg& m, const tr::SampleMeta&) {
            if (auto s = tr::toHeadState(m)) {
              std::cout << nlohmann::json{{"time", s->time},
                                          {"pan", s->pan},
                                          {"tilt", s->tilt},
                                          {"pan_rate", s->panRate},
                                          {"tilt_rate", s->tiltRate}}
                               .dump()
                        << std::endl;
              ++printed;
            }
          });
          sleepSeconds(0.005);
        }
      } else if (what == "truth") {
        tr::Topic<tr::SimTruthMsg> t(participant, tr::topicName(common.ns, tr::topic::kTruth));
        tr::Reader<tr::SimTruthMsg> r(participant, t, tr::stateQos());
        while (!done()) {
          r.take([&](const tr::SimTruthMsg& m, const tr::SampleMeta&) {
            const tr::SimTruth s = tr::fromMessage(m);
            std::cout
                << nlohmann::json{{"time", s.time},   {"x", s.x},        {"y", s.y},
                                  {"yaw", s.yaw},     {"pan", s.pan},    {"tilt", s.tilt},
                                  {"v", s.v},         {"w", s.w},        {"odometer", s.odometer},
                                  {"range", s.range}, {"frame", s.frame}}
                       .dump()
                << std::endl;
            ++printed;
          });
          sleepSeconds(0.005);
        }
      } else {
        tr::DdsStereoCamera cam(participant, tr::DdsStereoCameraOptions{common.ns});
        vsr::robot::StereoFrame f;
        while (!done()) {
          if (!cam.grab(f, 0.05)) continue;
          std::cout << nlohmann::json{{"time", f.time},
                                      {"sequence", f.sequence},
                                      {"width", f.left.width()},
                                      {"height", f.left.height()},
                                      {"latency", cam.lastTiming().transportLatency}}
                           .dump()
                    << std::endl;
          ++printed;
        }
      }
      return (count > 0 && printed < count) ? 1 : 0;
    }
    // param
    tr::ParameterClient client(participant, common.ns, node);
    const auto a = client.set(yaml, paramTimeout);
    if (!a)
      throw tr::DdsError("no answer from '" + node + "' within " + std::to_string(paramTimeout) +
                         " s");
    std::cout << nlohmann::json{{"revision", a->revision},
                                {"accepted", a->accepted},
                                {"message", a->message},
                                {"effective", a->effectiveYaml}}
                     .dump()
              << std::endl;
    const auto start = Clock::now();
    while (!tr::stopRequested() && since(start) < paramLinger) sleepSeconds(0.02);
    return a->accepted ? 0 : 1;
  });
}
