// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/world.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>

#include "world_publishers.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/simrover/sim_devices.h"
#include "vsrover/transport/camera.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/topics.h"
#include "vsrover/transport/waitset.h"

namespace vsr::simrover {
namespace {

namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void inRange(const char* field, double value, bool ok, const char* range) {
  if (!ok) {
    throw InvalidArgument(std::string("world option ") + field + " = " + formatNumber(value) +
                          " is outside " + range);
  }
}

// The servers' options for the scenario's base and the asked state period.
tr::DriveServerOptions driveOptions(const sim::Scenario& scenario, const WorldOptions& o) {
  tr::DriveServerOptions d;
  d.maxSpeed = scenario.sim.drive.maxSpeed;
  d.maxTurnRate = scenario.sim.drive.maxTurnRate;
  if (o.statePeriod || o.lockstep) d.statePeriod = o.statePeriod.value_or(0.005);
  return d;
}

tr::PanTiltServerOptions headOptions(const WorldOptions& o) {
  tr::PanTiltServerOptions h;
  if (o.statePeriod || o.lockstep) h.statePeriod = o.statePeriod.value_or(0.005);
  return h;
}

}  // namespace

void WorldOptions::validate() const {
  tr::validateNamespace(ns);
  tr::validateNamespace(publicNs);
  inRange("rate", rate, rate >= 1.0 && rate <= 1000.0, "1 .. 1000 steps per second");
  inRange("camera_rate", cameraRate, cameraRate > 0.0 && cameraRate <= 100.0,
          "(0, 100] frames per simulated second");
  inRange("time_scale", timeScale, timeScale > 0.0 && timeScale <= 100.0, "(0, 100]");
  if (lockstep && !cameras) {
    throw InvalidArgument("world option lockstep needs the cameras (cameras is off)");
  }
  lockstepOptions.validate();
}

struct World::Impl {
  Impl(const tr::Participant& participant, const sim::Scenario& scenario, const WorldOptions& o,
       tr::EventHandler ev)
      : options((o.validate(), o)),
        events(std::move(ev)),
        sim(scenario),
        rover(sim, /*withAttitude=*/false),
        drive(participant, rover.base, driveOptions(scenario, options), options.ns, events),
        pantilt(participant, rover.head, headOptions(options), options.ns, events),
        publishers(participant, options.ns, options.publicNs),
        waitset(participant) {
    if (options.cameras) {
      camera.emplace(participant, cameraModel(sim), tr::CameraServerOptions{}, options.ns);
    }
    if (options.lockstep) lockstep.emplace(participant, options.publicNs, options.lockstepOptions);
    drive.attach(waitset);
    pantilt.attach(waitset);
  }

  void info(const std::string& message) const {
    if (events) events(tr::EventLevel::kInfo, message);
  }
  void warn(const std::string& message) const {
    if (events) events(tr::EventLevel::kWarning, message);
  }
  [[nodiscard]] std::uint64_t frames() const { return rover.camera.frames(); }
  void publishClock() const { publishers.clock(sim.time()); }
  void publishTruth() const { publishers.truth(sim.truth(), frames()); }
  // Renders the pair at the current instant into `frame` (the renderer keeps the last frame's
  // buffers for the next one).
  void render() { rover.camera.grab(frame, 0.0); }
  void publishFrame() { camera->publish(frame); }

  void runLockstep(const std::function<bool()>& stop);
  void runFreely(const std::function<bool()>& stop);

  WorldOptions options;
  tr::EventHandler events;
  sim::Simulator sim;
  SimRobot rover;
  tr::DriveServer drive;
  tr::PanTiltServer pantilt;
  std::optional<tr::CameraServer> camera;
  WorldPublishers publishers;
  tr::WaitSet waitset;
  std::optional<Lockstep> lockstep;
  robot::StereoFrame frame;
};

// One frame period per answer of the controller (lockstep.h's sequence).
void World::Impl::runLockstep(const std::function<bool()>& stop) {
  Lockstep& ls = *lockstep;
  ls.attach(waitset);
  const double period = 1.0 / options.cameraRate;
  publishClock();
  publishTruth();
  render();
  ls.advanced();
  auto lastRepeat = Clock::now();
  auto lastReport = lastRepeat;
  std::uint64_t reportedFrames = 0;
  info("world ready (lockstep): namespace '" + options.ns + "', " + formatNumber(period) +
       " s per frame, answers from '" + tr::topicName(options.publicNs, tr::topic::kServoStatus) +
       "', timeout " + formatNumber(options.lockstepOptions.timeout) + " s");
  while (!stop()) {
    drive.process();
    pantilt.process();
    const LockstepStep next = ls.poll(sim.time(), drive);
    if (next.action == LockstepAction::kPublishFrame) {
      publishFrame();
      ls.framePublished();
    }
    if (next.action == LockstepAction::kAdvance) {
      rover.step(period);
      publishClock();
      publishTruth();
      render();
      ls.advanced();
      lastRepeat = Clock::now();
      continue;
    }
    // While waiting, repeat the clock and the truth for late joiners (a restarted servo needs a
    // clock sample).
    if (since(lastRepeat) >= 0.05) {
      publishClock();
      publishTruth();
      lastRepeat = Clock::now();
    }
    if (since(lastReport) >= 10.0) {
      info("t = " + formatFixed(sim.time(), 1) + " s: " +
           formatFixed(static_cast<double>(frames() - reportedFrames) / since(lastReport), 1) +
           " frames per wall-clock second, " + std::to_string(ls.answers()) + " answered, " +
           std::to_string(ls.timeouts()) + " timed out");
      reportedFrames = frames();
      lastReport = Clock::now();
    }
    if (next.wait > 0.0) waitset.wait(std::min(next.wait, 0.05));
  }
  info("lockstep: " + std::to_string(ls.answers()) + " frames answered by the controller, " +
       std::to_string(ls.timeouts()) + " advanced without an answer");
}

// Simulated time follows the wall clock (times the time scale), in steps of 1 / rate.
void World::Impl::runFreely(const std::function<bool()>& stop) {
  const auto tick = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options.rate));
  // A step covers at most four ticks: after a stall the world does not catch up.
  const double maxStep = 4.0 / options.rate;
  auto last = Clock::now();
  auto nextTick = last + tick;
  double nextFrame = sim.time();
  double nextTruth = sim.time();
  double behind = 0.0;
  bool warnedBehind = false;
  info("world ready: namespace '" + options.ns + "', " + formatNumber(options.rate) +
       " Hz steps, " + formatNumber(camera ? options.cameraRate : 0.0) + " frames/s, time x" +
       formatNumber(options.timeScale));
  while (!stop()) {
    drive.process();
    pantilt.process();
    const auto now = Clock::now();
    if (now >= nextTick) {
      const double wall = std::chrono::duration<double>(now - last).count();
      const double dt = std::min(wall, maxStep) * options.timeScale;
      behind += std::max(0.0, wall - maxStep) * options.timeScale;
      last = now;
      nextTick = std::max(nextTick + tick, now);
      rover.step(dt);
      publishClock();
      const double t = sim.time();
      if (camera && t >= nextFrame) {
        nextFrame += 1.0 / options.cameraRate;
        if (nextFrame < t) nextFrame = t + 1.0 / options.cameraRate;
        render();
        publishFrame();
      }
      if (t >= nextTruth) {
        nextTruth = t + 0.1;
        publishTruth();
      }
      if (behind > 1.0 && !warnedBehind) {
        warn("the world runs behind the wall clock (rendering or load): " + formatFixed(behind, 1) +
             " simulated seconds lost so far");
        warnedBehind = true;
      }
    }
    const double untilTick = std::chrono::duration<double>(nextTick - Clock::now()).count();
    waitset.wait(std::clamp(untilTick, 0.0, 0.05));
  }
}

World::World(const tr::Participant& participant, const sim::Scenario& scenario,
             const WorldOptions& options, tr::EventHandler events)
    : impl_(std::make_unique<Impl>(participant, scenario, options, std::move(events))) {}

World::~World() = default;

void World::run(const std::function<bool()>& stop) {
  if (impl_->lockstep) {
    impl_->runLockstep(stop);
  } else {
    impl_->runFreely(stop);
  }
  impl_->drive.stop("shutdown");
  impl_->info("world stopped at t = " + formatFixed(impl_->sim.time(), 2) + " s after " +
              std::to_string(impl_->frames()) + " frames");
}

const WorldOptions& World::options() const {
  return impl_->options;
}

const sim::Simulator& World::simulator() const {
  return impl_->sim;
}

std::uint64_t World::frames() const {
  return impl_->frames();
}

}  // namespace vsr::simrover
