// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>
#include <thread>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/figure.h"
#include "vsrover/report/files.h"
#include "vsrover/report/plot.h"
#include "vsrover/report/progress.h"
#include "vsrover/simrover/sim_calibration.h"

namespace vsr::simrover {
namespace {

std::string f3(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
}

void check(const char* field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InvalidArgument(std::string("Monte Carlo option ") + field + " = " + f3(v) +
                          " is outside [" + f3(lo) + ", " + f3(hi) + "]");
  }
}

// A reproducible random stream per seed.
struct Rand {
  std::mt19937_64 g;
  explicit Rand(std::uint64_t seed) : g(seed * 0x9E3779B97F4A7C15ULL + 0x5EED) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(g); }
  double sign() { return pick(2) == 0 ? -1.0 : 1.0; }
};

// A texture for a feature: real textures from the Debian data packages, or procedural ones.
std::string textureYaml(Rand& r, int kind, int seed) {
  switch (kind) {
    case 0: return "{file: gravel.png, contrast: 1.2, seed: " + std::to_string(seed) + "}";
    case 1: return "{file: moon.png, contrast: 1.3}";
    case 2:
      return "{procedural: cells, size: 256, scale: " + std::to_string(28 + r.pick(24)) +
             ", seed: " + std::to_string(seed) + ", contrast: 1.2}";
    default: return "{file: grass.png, contrast: 1.3, seed: " + std::to_string(seed) + "}";
  }
}

}  // namespace

void MonteCarloOptions::validate() const {
  check("min_distance", minDistance, 3.0, 60.0);
  check("max_distance", maxDistance, minDistance, 60.0);
  check("max_bearing_deg", maxBearingDeg, 0.0, 40.0);
  check("jolts", jolts, 0, 6);
  check("max_jolt_deg", maxJoltDeg, 0.0, 8.0);
  check("min_jolt_deg", minJoltDeg, 0.0, maxJoltDeg);
  check("rock_density", rockDensity, 0.0, 0.5);
  check("max_gain_drift_per_min", maxGainDriftPerMin, 0.0, 0.5);
  check("max_offset_drift_per_min", maxOffsetDriftPerMin, 0.0, 50.0);
  check("distractors", distractors, 0, 6);
}

std::string monteCarloScenarioYaml(std::uint64_t seed, const MonteCarloOptions& o) {
  o.validate();
  Rand r(seed);
  const double dist = r.uniform(o.minDistance, o.maxDistance);
  const double bearing = r.uniform(-o.maxBearingDeg, o.maxBearingDeg) * kRadPerDeg;
  // The target's front face stands dist metres from the start, along `bearing`; the rover
  // starts at the origin heading +x.
  const double tx = dist * std::cos(bearing);
  const double ty = dist * std::sin(bearing);
  const int shape = r.pick(2);  // box (ledge, outcrop) or dome (boulder)
  const double width = r.uniform(1.0, 2.2);
  const double height = r.uniform(0.6, 1.1);
  const double depth = r.uniform(0.8, 1.4);
  const int kind = r.pick(4);
  const int texSeed = 10 + r.pick(1000);
  const double texel = r.uniform(0.0025, 0.004);
  std::ostringstream y;
  y << "# Monte Carlo scenario (vsr-sim batch), seed " << seed << "\n";
  y << "name: mc-" << seed << "\n";
  y << "description: \"Generated: target " << formatFixedOr(dist, 1, "n/a") << " m away at "
    << formatFixedOr(bearing / kRadPerDeg, 1, "n/a") << " deg, rocky ground, " << o.jolts
    << " wheel-side rocks, lighting drift, " << o.distractors << " look-alikes.\"\n";
  y << "seed: " << seed << "\n";
  const double xmax = dist + 8.0;
  y << "terrain:\n  origin: [-6, " << formatFixedOr(-(dist * 0.6 + 8.0), 2, "n/a") << "]\n  size: ["
    << formatFixedOr(xmax + 6.0, 2, "n/a") << ", "
    << formatFixedOr(2.0 * (dist * 0.6 + 8.0), 2, "n/a") << "]\n  spacing: 0.2\n";
  y << "  rolling: [{amplitude: " << formatFixedOr(r.uniform(0.03, 0.12), 3, "n/a")
    << ", wavelength: " << formatFixedOr(r.uniform(4.0, 8.0), 2, "n/a") << "}]\n";
  // Rocks under one side of the wheels on the way: a rock of height h under the middle wheel
  // rolls the mast by atan(h / track) / 2 (rover.h), so h = track * tan(2 roll).
  y << "  rocks: [";
  for (int k = 0; k < o.jolts; ++k) {
    const double roll = r.uniform(o.minJoltDeg, o.maxJoltDeg) * kRadPerDeg;
    const double h = 0.8 * std::tan(2.0 * roll);
    const double s = (k + 1.0) / (o.jolts + 1.0) * std::max(1.0, dist - 3.0);
    const double side = r.sign() * 0.4;  // a wheel line of the 0.8 m track
    // On the rover's path: the drive law heads the body centre for the target.
    const double off = side;
    const double px = s * std::cos(bearing) - off * std::sin(bearing);
    const double py = s * std::sin(bearing) + off * std::cos(bearing);
    y << (k > 0 ? ", " : "") << "{x: " << formatFixedOr(px, 3, "n/a")
      << ", y: " << formatFixedOr(py, 3, "n/a") << ", height: " << formatFixedOr(h, 3, "n/a")
      << ", radius: " << formatFixedOr(r.uniform(0.25, 0.32), 3, "n/a") << "}";
  }
  y << "]\n";
  y << "  random_rocks: {density: " << formatFixedOr(o.rockDensity, 3, "n/a")
    << ", height: [0.02, 0.06], radius: [0.08, 0.2],\n"
    << "                 keep_clear: [{x: 0, y: 0, radius: 1.5}, {x: "
    << formatFixedOr(tx, 2, "n/a") << ", y: " << formatFixedOr(ty, 2, "n/a")
    << ", radius: 2.5}]}\n";
  y << "ground: {texture: {file: gravel.png}, texel_m: 0.005}\n";
  y << "features:\n";
  const std::string tex = textureYaml(r, kind, texSeed);
  const auto feature = [&](const std::string& name, double x, double yy, double yaw,
                           bool distractor, const std::string& t) {
    y << "  - name: " << name << "\n    shape: " << (shape == 0 ? "box" : "dome")
      << "\n    position: [" << formatFixedOr(x, 3, "n/a") << ", " << formatFixedOr(yy, 3, "n/a")
      << "]\n    yaw_deg: " << formatFixedOr(yaw, 1, "n/a") << "\n    size: ["
      << formatFixedOr(depth, 2, "n/a") << ", " << formatFixedOr(width, 2, "n/a") << ", "
      << formatFixedOr(height, 2, "n/a") << "]\n    relief: 0.05\n    texture: " << t
      << "\n    texel_m: " << formatFixedOr(texel, 4, "n/a") << "\n";
    if (distractor) y << "    distractor: true\n";
  };
  // The feature's origin is behind its front face by half its depth (boxes and domes).
  const double cx = tx + 0.5 * depth * std::cos(bearing);
  const double cy = ty + 0.5 * depth * std::sin(bearing);
  const double faceYaw = bearing / kRadPerDeg + 180.0 + r.uniform(-15.0, 15.0);
  feature("target", cx, cy, faceYaw, false, tex);
  for (int k = 0; k < o.distractors; ++k) {
    // Look-alikes 1.8-3.5 m to the side (alternating), a little nearer or further; the first one
    // has exactly the target's texture, the others the same kind with another seed.
    const double lateral =
        (k % 2 == 0 ? 1.0 : -1.0) * r.uniform(1.8 + width * 0.5, 3.5 + width * 0.5);
    const double along = r.uniform(-1.5, 1.5);
    const double dx = cx + along * std::cos(bearing) - lateral * std::sin(bearing);
    const double dy = cy + along * std::sin(bearing) + lateral * std::cos(bearing);
    feature("lookalike-" + std::to_string(k + 1), dx, dy, faceYaw + r.uniform(-20.0, 20.0), true,
            k == 0 ? tex : textureYaml(r, kind, texSeed + 17 * (k + 1)));
  }
  y << "target: {feature: target, point: [" << formatFixedOr(r.uniform(-0.2, 0.2) * width, 3, "n/a")
    << ", " << formatFixedOr(r.uniform(0.35, 0.65) * height, 3, "n/a") << "]}\n";
  // Start heading within a few degrees of the target (the rover turns at once, before the rocks).
  y << "rover:\n  start: {x: 0, y: 0, yaw_deg: "
    << formatFixedOr(bearing / kRadPerDeg + r.uniform(-4.0, 4.0), 1, "n/a") << "}\n";
  y << "lighting: {gain_drift_per_min: "
    << formatFixedOr(r.uniform(-o.maxGainDriftPerMin, o.maxGainDriftPerMin), 4, "n/a")
    << ", offset_drift_per_min: "
    << formatFixedOr(r.uniform(-o.maxOffsetDriftPerMin, o.maxOffsetDriftPerMin), 2, "n/a")
    << ", gain_jitter: 0.01}\n";
  y << "route: {speed: 0.07, stop_distance: 2.0, max_time_s: 900}\n";
  return y.str();
}

sim::Scenario makeMonteCarloScenario(std::uint64_t seed, const MonteCarloOptions& options) {
  return sim::parseScenario(monteCarloScenarioYaml(seed, options),
                            "mc-" + std::to_string(seed) + ".yaml");
}

std::string BatchResult::markdownTable() const {
  std::ostringstream s;
  s << "| | ";
  for (const std::string& p : options.presets) s << p << " preset | ";
  s << "\n| --- |";
  for (std::size_t i = 0; i < options.presets.size(); ++i) s << " --- |";
  s << "\n";
  const auto row = [&](const std::string& name, auto&& cell) {
    s << "| " << name << " |";
    for (const std::string& p : options.presets) s << " " << cell(totals.at(p)) << " |";
    s << "\n";
  };
  row("**success** (arrived, true range < 2 m, fixated < 3 px at 128x120)",
      [](const BatchTotals& t) {
        return "**" + std::to_string(t.reached) + " / " + std::to_string(t.runs) + " = " +
               formatFixedOr(100.0 * t.rate(), 0, "n/a") + " %**";
      });
  row("arrived (controller stopped at the feature)",
      [](const BatchTotals& t) { return std::to_string(t.arrived); });
  row("true range < 2 m", [](const BatchTotals& t) { return std::to_string(t.withinRange); });
  row("fixated within 3 px (128x120)",
      [](const BatchTotals& t) { return std::to_string(t.fixated); });
  row("final true range, mean / max (m, arrived runs)", [](const BatchTotals& t) {
    return formatFixedOr(t.meanFinalRange, 2, "n/a") + " / " +
           formatFixedOr(t.maxFinalRange, 2, "n/a");
  });
  row("final fixation error, mean / max (px at 128x120)", [](const BatchTotals& t) {
    return formatFixedOr(t.meanFixation128, 2, "n/a") + " / " +
           formatFixedOr(t.maxFixation128, 2, "n/a");
  });
  row("mean approach speed (cm/s)",
      [](const BatchTotals& t) { return formatFixedOr(t.meanSpeed * 100.0, 1, "n/a"); });
  row("chassis roll met, mean / max (deg)", [](const BatchTotals& t) {
    return formatFixedOr(t.meanMaxRollDeg, 1, "n/a") + " / " +
           formatFixedOr(t.maxRollDeg, 1, "n/a");
  });
  row("runs with a target loss",
      [](const BatchTotals& t) { return std::to_string(t.runsWithLoss); });
  row("losses / re-acquisitions", [](const BatchTotals& t) {
    return std::to_string(t.losses) + " / " + std::to_string(t.reacquisitions);
  });
  row("loss causes", [](const BatchTotals& t) {
    std::string c;
    for (const auto& [k, n] : t.lossCauses)
      c += (c.empty() ? "" : ", ") + k + " " + std::to_string(n);
    return c.empty() ? std::string("-") : c;
  });
  row("failures", [](const BatchTotals& t) {
    std::string c;
    for (const auto& [k, n] : t.failures)
      c += (c.empty() ? "" : "; ") + k + ": " + std::to_string(n);
    return c.empty() ? std::string("-") : c;
  });
  return s.str();
}

std::string BatchResult::runsTable() const {
  std::ostringstream s;
  const bool paper =
      std::any_of(runs.begin(), runs.end(), [](const BatchRun& r) { return !r.paper.empty(); });
  s << "| scenario |" << (paper ? " the paper (field) |" : "");
  for (const std::string& p : options.presets) {
    s << " " << p
      << ": reached | driven (m) | time (min) | speed (cm/s) | final range (m) | fixation (px at "
         "128x120) | losses |";
  }
  s << "\n| --- |" << (paper ? " --- |" : "");
  for (std::size_t i = 0; i < options.presets.size(); ++i)
    s << " --- | --- | --- | --- | --- | --- | --- |";
  s << "\n";
  const std::size_t np = options.presets.size();
  for (std::size_t i = 0; i + np <= runs.size(); i += np) {
    const BatchRun& first = runs[i];
    s << "| " << first.summary.scenario << " |";
    if (paper) s << " " << (first.paper.empty() ? "-" : first.paper) << " |";
    for (std::size_t k = 0; k < np; ++k) {
      const BatchRun& r = runs[i + k];
      const RunSummary& m = r.summary;
      if (!r.error.empty()) {
        s << " error | | | | | | |";
        continue;
      }
      s << " "
        << (m.reached
                ? "**yes**"
                : "no (" + m.finalState + (m.arrived && !m.withinRange ? ", beyond 2 m" : "") +
                      (m.arrived && !m.fixated ? ", not fixated" : "") + ")")
        << " | " << formatFixedOr(m.distanceDriven, 2, "n/a") << " | "
        << formatFixedOr(m.simTime / 60.0, 1, "n/a") << " | "
        << formatFixedOr(m.meanSpeed * 100.0, 1, "n/a") << " | "
        << formatFixedOr(m.finalTrueRange, 2, "n/a") << " | "
        << formatFixedOr(m.fixationError128, 2, "n/a") << " | " << m.losses << " |";
    }
    s << "\n";
  }
  return s.str();
}

BatchResult runBatch(const BatchOptions& options) {
  options.scenarios.validate();
  const bool files = !options.files.empty();
  if (!files && options.seeds < 1)
    throw InvalidArgument("batch: seeds = " + std::to_string(options.seeds) + " must be >= 1");
  if (options.jobs < 1)
    throw InvalidArgument("batch: jobs = " + std::to_string(options.jobs) + " must be >= 1");
  if (options.presets.empty()) throw InvalidArgument("batch: no presets");
  for (const std::string& p : options.presets) (void)control::ServoOptions::preset(p);
  const auto wall0 = std::chrono::steady_clock::now();

  BatchResult result;
  result.options = options;
  // The generated scenarios keep the default cameras: one calibration for every run (per
  // correlator settings; both presets use the paper's 128x120 correlator).
  // (Scenario files may have other cameras: each of their runs calibrates its own.)
  std::map<std::string, StereoCalibration> calibrations;
  for (const std::string& p : files ? std::vector<std::string>{} : options.presets) {
    const control::ServoOptions so = control::ServoOptions::preset(p);
    const sim::Scenario s0 = makeMonteCarloScenario(options.firstSeed, options.scenarios);
    calibrations.emplace(p, calibrateSimCameras(s0.sim, s0.dataPath, so.range, 1).calibration);
  }

  const std::size_t np = options.presets.size();
  const std::size_t total =
      (files ? options.files.size() : static_cast<std::size_t>(options.seeds)) * np;
  result.runs.resize(total);
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> done{0};
  std::mutex mutex;
  report::ProgressOptions po;
  po.quiet = !options.progress;
  report::Progress progress("batch", total, po);
  const auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= total) break;
      BatchRun& run = result.runs[i];
      run.seed = files ? 0 : options.firstSeed + i / np;
      run.preset = options.presets[i % np];
      if (files) run.file = options.files[i / np].string();
      try {
        const sim::Scenario s = files ? sim::loadScenario(options.files[i / np])
                                      : makeMonteCarloScenario(run.seed, options.scenarios);
        if (files) run.seed = s.seed;
        run.paper = s.paper;
        RunOptions ro;
        ro.preset = run.preset;
        ro.servo = control::ServoOptions::preset(run.preset);
        if (!files) ro.calibration = calibrations.at(run.preset);
        ro.progress = false;
        if (options.runOutputs) {
          ro.out = options.out / "runs" / run.preset /
                   (files ? std::filesystem::path(run.file).stem().string()
                          : "seed_" + std::to_string(run.seed));
        }
        run.summary = runClosedLoop(s, ro);
      } catch (const std::exception& e) {
        run.error = e.what();
        run.summary.scenario = files ? std::filesystem::path(run.file).stem().string()
                                     : "mc-" + std::to_string(run.seed);
        run.summary.preset = run.preset;
        run.summary.finalState = "error";
      }
      const std::lock_guard<std::mutex> lock(mutex);
      progress.update(++done);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < options.jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  progress.finish();

  for (const std::string& p : options.presets) {
    BatchTotals t;
    int arrivedN = 0, droveN = 0;
    double rollSum = 0.0;
    for (const BatchRun& run : result.runs) {
      if (run.preset != p) continue;
      const RunSummary& s = run.summary;
      ++t.runs;
      t.reached += s.reached ? 1 : 0;
      t.arrived += s.arrived ? 1 : 0;
      t.withinRange += s.withinRange ? 1 : 0;
      t.fixated += s.fixated ? 1 : 0;
      t.losses += s.losses;
      t.reacquisitions += s.reacquisitions;
      t.runsWithLoss += s.losses > 0 ? 1 : 0;
      for (const LossEvent& e : s.lossEvents) ++t.lossCauses[e.cause];
      if (s.arrived) {
        ++arrivedN;
        t.meanFinalRange += s.finalTrueRange;
        t.maxFinalRange = std::max(t.maxFinalRange, s.finalTrueRange);
        t.meanFixation128 += s.fixationError128;
        t.maxFixation128 = std::max(t.maxFixation128, s.fixationError128);
      }
      if (std::isfinite(s.meanSpeed) && s.driveTime > 0.0) {
        ++droveN;
        t.meanSpeed += s.meanSpeed;
      }
      rollSum += s.maxRollDeg;
      t.maxRollDeg = std::max(t.maxRollDeg, s.maxRollDeg);
      if (!s.reached) {
        std::string why;
        if (!run.error.empty()) {
          why = "error";
        } else if (!s.arrived) {
          why = "ended " + s.finalState;
        } else if (!s.withinRange) {
          why = "stopped beyond 2 m";
        } else {
          why = "fixation > 3 px";
        }
        ++t.failures[why];
      }
    }
    if (arrivedN > 0) {
      t.meanFinalRange /= arrivedN;
      t.meanFixation128 /= arrivedN;
    }
    if (droveN > 0) t.meanSpeed /= droveN;
    if (t.runs > 0) t.meanMaxRollDeg = rollSum / t.runs;
    result.totals[p] = t;
  }
  result.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

void writeBatch(const BatchResult& result) {
  const BatchOptions& o = result.options;
  if (o.out.empty()) throw InvalidArgument("batch: no output folder");
  std::filesystem::create_directories(o.out);
  if (o.files.empty()) std::filesystem::create_directories(o.out / "scenarios");
  for (int k = 0; o.files.empty() && k < o.seeds; ++k) {
    const std::uint64_t seed = o.firstSeed + static_cast<std::uint64_t>(k);
    report::writeTextFile(o.out / "scenarios" / ("seed_" + std::to_string(seed) + ".yaml"),
                          monteCarloScenarioYaml(seed, o.scenarios));
  }
  nlohmann::json runs = nlohmann::json::array();
  report::CsvWriter csv(
      o.out / "batch.csv",
      {"seed", "preset", "reached", "arrived", "within_range", "fixated", "final_state",
       "start_range_m", "final_true_range_m", "final_estimated_range_m",
       "fixation_error_px_128x120", "distance_m", "sim_time_s", "mean_speed_mps", "losses",
       "reacquisitions", "max_roll_deg", "end_reason"},
      report::CsvOptions{.decimals = 4, .flushEachRow = false});
  for (const BatchRun& r : result.runs) {
    const RunSummary& s = r.summary;
    nlohmann::json j = s.toJson();
    j["seed"] = r.seed;
    if (!r.file.empty()) j["file"] = r.file;
    if (!r.paper.empty()) j["paper"] = r.paper;
    if (!r.error.empty()) j["error"] = r.error;
    runs.push_back(j);
    csv.row(static_cast<long>(r.seed), r.preset, s.reached ? 1 : 0, s.arrived ? 1 : 0,
            s.withinRange ? 1 : 0, s.fixated ? 1 : 0, s.finalState, s.startRange, s.finalTrueRange,
            s.finalEstimatedRange, s.fixationError128, s.distanceDriven, s.simTime, s.meanSpeed,
            s.losses, s.reacquisitions, s.maxRollDeg, r.error.empty() ? s.endReason : r.error);
  }
  csv.close();
  nlohmann::json totals;
  for (const auto& [p, t] : result.totals) {
    totals[p] = {{"runs", t.runs},
                 {"reached", t.reached},
                 {"success_rate", t.rate()},
                 {"arrived", t.arrived},
                 {"within_range", t.withinRange},
                 {"fixated", t.fixated},
                 {"losses", t.losses},
                 {"reacquisitions", t.reacquisitions},
                 {"runs_with_loss", t.runsWithLoss},
                 {"mean_final_range_m", t.meanFinalRange},
                 {"max_final_range_m", t.maxFinalRange},
                 {"mean_fixation_px_128x120", t.meanFixation128},
                 {"max_fixation_px_128x120", t.maxFixation128},
                 {"mean_speed_mps", t.meanSpeed},
                 {"max_roll_deg", t.maxRollDeg},
                 {"loss_causes", t.lossCauses},
                 {"failures", t.failures}};
  }
  const MonteCarloOptions& m = o.scenarios;
  std::vector<std::string> fileNames;
  for (const auto& f : o.files) fileNames.push_back(f.string());
  nlohmann::json doc{{"seeds", o.files.empty() ? o.seeds : 0},
                     {"files", fileNames},
                     {"first_seed", o.firstSeed},
                     {"presets", o.presets},
                     {"scenarios",
                      {{"distance_m", {m.minDistance, m.maxDistance}},
                       {"max_bearing_deg", m.maxBearingDeg},
                       {"jolts", m.jolts},
                       {"jolt_deg", {m.minJoltDeg, m.maxJoltDeg}},
                       {"rock_density", m.rockDensity},
                       {"max_gain_drift_per_min", m.maxGainDriftPerMin},
                       {"max_offset_drift_per_min", m.maxOffsetDriftPerMin},
                       {"distractors", m.distractors}}},
                     {"wall_time_s", result.wallTime},
                     {"totals", totals},
                     {"runs", runs}};
  report::writeTextFile(o.out / "batch.json", doc.dump(2) + "\n");
  report::writeTextFile(o.out / "table.md", result.markdownTable());
  report::writeTextFile(o.out / "runs.md", result.runsTable());

  // Figures: final range and fixation error per seed, one series per preset.
  const std::size_t nScenarios =
      o.files.empty() ? static_cast<std::size_t>(o.seeds) : o.files.size();
  report::Figure fig(1, 2,
                     "vsr-sim batch: " + std::to_string(nScenarios) +
                         (o.files.empty() ? " Monte Carlo scenarios" : " scenario files"));
  report::Plot& a = fig.at(0, 0);
  const char* xl = o.files.empty() ? "seed" : "scenario (order of runs.md)";
  a.title("final true range (arrived runs)").xlabel(xl).ylabel("m");
  report::Plot& b = fig.at(0, 1);
  b.title("final fixation error (arrived runs)").xlabel(xl).ylabel("px at 128x120");
  for (const std::string& p : o.presets) {
    std::vector<double> sx, range, fix;
    for (const BatchRun& r : result.runs) {
      if (r.preset != p || !r.summary.arrived) continue;
      sx.push_back(o.files.empty() ? static_cast<double>(r.seed)
                                   : static_cast<double>(&r - result.runs.data()) /
                                             static_cast<double>(o.presets.size()) +
                                         1.0);
      range.push_back(r.summary.finalTrueRange);
      fix.push_back(r.summary.fixationError128);
    }
    a.points(p, sx, range);
    b.points(p, sx, fix);
  }
  a.hline(2.0, "goal 2 m");
  b.hline(3.0, "goal 3 px");
  fig.save(o.out / "batch.png", Size{800, 500});
}

}  // namespace vsr::simrover
