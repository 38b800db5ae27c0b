// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Monte Carlo batches of the closed loop (`vsr-sim batch`): scenarios generated from a seed
/// over rocky terrain, with wheel-side rocks that jolt the chassis in roll (up to +-5 deg),
/// lighting drift, look-alike distractors and a randomised target, start heading and texture;
/// each run with every preset asked for, and a table of the success rates side by side.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/closed_loop.h"

namespace vsr::simrover {

/// What the generated scenarios vary.
struct MonteCarloOptions {
  double minDistance = 6.0;  ///< Range band of the target from the start (m, 3 .. 60).
  double maxDistance = 10.0;
  double maxBearingDeg = 12.0;        ///< The target up to this far off the start heading (deg).
  int jolts = 2;                      ///< Wheel-side rocks on the way (0 .. 6).
  double maxJoltDeg = 5.0;            ///< Roll of the mast they cause, up to (deg, 0 .. 8).
  double minJoltDeg = 1.0;            ///< ... at least (deg).
  double rockDensity = 0.05;          ///< Random rocks per square metre (rocky terrain).
  double maxGainDriftPerMin = 0.08;   ///< |gain drift| up to this per minute.
  double maxOffsetDriftPerMin = 6.0;  ///< |offset drift| up to this (grey levels per minute).
  int distractors = 2;                ///< Look-alike features near the target (0 .. 6).

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// The scenario of \p seed as YAML (parseScenario() reads it; vsr-sim batch saves it so any
/// run can be repeated with vsr-sim run).
std::string monteCarloScenarioYaml(std::uint64_t seed, const MonteCarloOptions& options);
/// The same, parsed.
sim::Scenario makeMonteCarloScenario(std::uint64_t seed, const MonteCarloOptions& options);

/// How to run a batch.
struct BatchOptions {
  MonteCarloOptions scenarios;
  int seeds = 50;               ///< Number of scenarios (>= 1).
  std::uint64_t firstSeed = 1;  ///< Seeds firstSeed .. firstSeed + seeds - 1.
  std::vector<std::string> presets{"default", "paper"};  ///< Controller presets to compare.
  int jobs = 1;                                          ///< Runs in parallel (threads, >= 1).
  std::filesystem::path out;  ///< Output folder (required by writeBatch()).
  bool runOutputs = false;    ///< Also write every run's summary, telemetry and figures.
  bool progress = true;
  /// Run these scenario files instead of generated scenarios (seeds, firstSeed and scenarios
  /// are then unused; each run calibrates its own scenario's cameras). Empty: Monte Carlo.
  std::vector<std::filesystem::path> files;
};

/// One run of a batch.
struct BatchRun {
  std::uint64_t seed = 0;
  std::string preset;
  std::string file;   ///< Scenario file (BatchOptions::files), else empty.
  std::string paper;  ///< The scenario's `paper` text (its field result in the paper), if any.
  RunSummary summary;
  std::string error;  ///< When the run threw (counted as a failure).
};

/// Per-preset totals.
struct BatchTotals {
  int runs = 0;
  int reached = 0;
  int arrived = 0;
  int withinRange = 0;
  int fixated = 0;
  int losses = 0;
  int reacquisitions = 0;
  int runsWithLoss = 0;
  double meanFinalRange = 0.0;  ///< Over arrived runs.
  double maxFinalRange = 0.0;
  double meanFixation128 = 0.0;  ///< Over arrived runs.
  double maxFixation128 = 0.0;
  double meanSpeed = 0.0;  ///< Over runs that drove.
  double meanMaxRollDeg = 0.0;
  double maxRollDeg = 0.0;
  std::map<std::string, int> lossCauses;
  std::map<std::string, int> failures;  ///< Why runs failed (final state or goal missed).
  [[nodiscard]] double rate() const { return runs > 0 ? static_cast<double>(reached) / runs : 0.0; }
};

/// A batch's results.
struct BatchResult {
  BatchOptions options;
  std::vector<BatchRun> runs;                 ///< Seed-major, presets in options order.
  std::map<std::string, BatchTotals> totals;  ///< By preset.
  double wallTime = 0.0;
  /// The Markdown table of the presets side by side (success rate first).
  [[nodiscard]] std::string markdownTable() const;
  /// One row per scenario, the presets side by side: reached, distance driven, time, speed,
  /// final true range, fixation error, losses (and the paper's field result when given).
  [[nodiscard]] std::string runsTable() const;
};

/// Runs the batch (calibrates the simulated cameras once for all runs).
BatchResult runBatch(const BatchOptions& options);

/// Writes batch.json, batch.csv, table.md (runsTable() in runs.md), scenarios/seed_N.yaml
/// (Monte Carlo) and the figure batch.png (final range and fixation per run) into options.out.
void writeBatch(const BatchResult& result);

}  // namespace vsr::simrover
