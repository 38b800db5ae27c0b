// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Runs trackers over rendered sequences and summarises: success rate (sequences tracked to the
/// end within the tolerance of the truth), errors and time per frame; JSON, a Markdown table and
/// a PNG figure.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsrover/trackeval/sequences.h"

namespace vsr::trackeval {

/// One tracker on one sequence.
struct TrackRun {
  bool initialised = false;  ///< The tracker accepted the designation.
  /// Tracked to the end: the tracker holds the target on the last frame, within tolerance.
  bool success = false;
  /// Strict: held and within tolerance on every frame.
  bool strict = false;
  /// Loose: held on the last frame and within the loose tolerance (5 px): the target is still
  /// followed, if not to the pixel.
  bool loose = false;
  int lostFrame = -1;         ///< First frame the tracker reported loss (-1: never).
  double finalError = 0.0;    ///< Pixels, last frame.
  double maxError = 0.0;      ///< Pixels, over the held frames.
  std::vector<double> error;  ///< Per frame (frame 0: 0).
  std::vector<bool> held;     ///< Per frame: the tracker reported the target.
  double seconds = 0.0;       ///< Time spent in update() over the sequence.
  int updates = 0;
};

/// Summary of one tracker over a group of sequences.
struct Summary {
  int sequences = 0;
  int success = 0;
  int strict = 0;
  int loose = 0;
  double successRate = 0.0;  ///< success / sequences.
  double strictRate = 0.0;
  double looseRate = 0.0;
  /// Mean per-frame error over the sequences tracked to the end (pixels): accuracy while tracking.
  double meanErrorTracked = 0.0;
  /// Median per-frame error over all held frames (pixels).
  double medianError = 0.0;
  double msPerFrame = 0.0;  ///< Mean time per update().
};

/// Everything an evaluation produced.
struct Evaluation {
  double tolerance = 2.0;             ///< Pixels.
  double looseTolerance = 5.0;        ///< Pixels (max(5, 2.5 tolerance)).
  std::vector<std::string> trackers;  ///< Ids.
  std::vector<std::string> labels;    ///< Names.
  std::vector<SequenceSpec> sequences;
  std::vector<std::vector<TrackRun>> runs;  ///< [sequence][tracker].

  /// Summary of tracker \p t over the sequences whose set is in \p sets (empty: all).
  [[nodiscard]] Summary summary(std::size_t t, const std::vector<std::string>& sets = {}) const;
};

/// Called after each (sequence, tracker) run: done, total.
using ProgressFn = std::function<void(std::size_t, std::size_t)>;

/// Renders each sequence once and runs every tracker on it. OpenCV runs single-threaded.
Evaluation evaluate(const std::vector<SequenceSpec>& specs,
                    const std::vector<std::string>& trackers, const TextureLibrary& textures,
                    double tolerance = 2.0, const ProgressFn& progress = {});

/// JSON: per tracker, per set and goal summaries; with \p perSequence, every run too.
nlohmann::json toJson(const Evaluation& e, bool perSequence = false);
/// Markdown table: one row per tracker, success per set, goal set, errors and time.
std::string markdownTable(const Evaluation& e);
/// A 2x2 PNG figure: success by set; goal-set success vs time per frame; fraction of goal-set
/// sequences held within tolerance, frame by frame; median goal-set error by frame.
void savePlot(const Evaluation& e, const std::filesystem::path& path);

}  // namespace vsr::trackeval
