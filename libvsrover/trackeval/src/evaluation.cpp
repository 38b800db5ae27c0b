// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/trackeval/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <opencv2/core/utility.hpp>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/report/figure.h"
#include "vsrover/trackeval/peers.h"

namespace vsr::trackeval {
namespace {

bool inSets(const std::string& set, const std::vector<std::string>& sets) {
  return sets.empty() || std::find(sets.begin(), sets.end(), set) != sets.end();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

nlohmann::json summaryJson(const Summary& s) {
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  return {{"sequences", s.sequences},
          {"success", s.success},
          {"success_rate", s.successRate},
          {"strict", s.strict},
          {"strict_rate", s.strictRate},
          {"loose", s.loose},
          {"loose_rate", s.looseRate},
          {"mean_error_tracked_px", num(s.meanErrorTracked)},
          {"median_error_px", num(s.medianError)},
          {"ms_per_frame", num(s.msPerFrame)}};
}

}  // namespace

Summary Evaluation::summary(std::size_t t, const std::vector<std::string>& sets) const {
  Summary s;
  std::vector<double> heldErrors;
  double trackedSum = 0.0;
  long trackedFrames = 0;
  double seconds = 0.0;
  long updates = 0;
  for (std::size_t q = 0; q < sequences.size(); ++q) {
    if (!inSets(sequences[q].set, sets)) continue;
    const TrackRun& r = runs[q][t];
    ++s.sequences;
    s.success += r.success ? 1 : 0;
    s.strict += r.strict ? 1 : 0;
    s.loose += r.loose ? 1 : 0;
    seconds += r.seconds;
    updates += r.updates;
    for (std::size_t k = 1; k < r.error.size(); ++k) {
      if (r.held[k]) heldErrors.push_back(r.error[k]);
      if (r.success) {
        trackedSum += r.error[k];
        ++trackedFrames;
      }
    }
  }
  if (s.sequences > 0) {
    s.successRate = static_cast<double>(s.success) / s.sequences;
    s.strictRate = static_cast<double>(s.strict) / s.sequences;
    s.looseRate = static_cast<double>(s.loose) / s.sequences;
  }
  s.meanErrorTracked = trackedFrames > 0 ? trackedSum / static_cast<double>(trackedFrames)
                                         : std::numeric_limits<double>::quiet_NaN();
  s.medianError = median(heldErrors);
  s.msPerFrame = updates > 0 ? 1e3 * seconds / static_cast<double>(updates)
                             : std::numeric_limits<double>::quiet_NaN();
  return s;
}

Evaluation evaluate(const std::vector<SequenceSpec>& specs,
                    const std::vector<std::string>& trackers, const TextureLibrary& textures,
                    double tolerance, const ProgressFn& progress) {
  cv::setNumThreads(1);  // one core for every tracker, as the paper's and the bench's figures
  Evaluation e;
  e.tolerance = tolerance;
  e.looseTolerance = std::max(5.0, 2.5 * tolerance);
  e.trackers = trackers;
  e.sequences = specs;
  for (const auto& id : trackers) e.labels.push_back(makeTracker(id)->label());
  const std::size_t total = specs.size() * trackers.size();
  std::size_t done = 0;
  for (const auto& spec : specs) {
    const Sequence seq = render(spec, textures);
    std::vector<TrackRun> row;
    for (const auto& id : trackers) {
      auto tracker = makeTracker(id);
      TrackRun r;
      const std::size_t n = seq.frames.size();
      r.error.assign(n, std::numeric_limits<double>::quiet_NaN());
      r.held.assign(n, false);
      r.initialised = tracker->init(seq.frames[0].image, seq.frames[0].truth);
      if (r.initialised) {
        r.error[0] = 0.0;
        r.held[0] = true;
        bool allWithin = true;
        for (std::size_t k = 1; k < n; ++k) {
          cv::Point2d p;
          const auto t0 = std::chrono::steady_clock::now();
          const bool held = tracker->update(seq.frames[k].image, p);
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double own = tracker->lastTrackerSeconds();
          r.seconds += own >= 0.0 ? own : wall;
          ++r.updates;
          const double err = std::hypot(p.x - seq.frames[k].truth.x, p.y - seq.frames[k].truth.y);
          r.error[k] = std::isfinite(err) ? err : std::numeric_limits<double>::infinity();
          r.held[k] = held;
          if (!held && r.lostFrame < 0) r.lostFrame = static_cast<int>(k);
          if (held) r.maxError = std::max(r.maxError, r.error[k]);
          allWithin = allWithin && held && r.error[k] <= tolerance;
        }
        r.finalError = r.error[n - 1];
        r.success = r.held[n - 1] && r.finalError <= tolerance;
        r.strict = allWithin;
        r.loose = r.held[n - 1] && r.finalError <= e.looseTolerance;
      }
      row.push_back(std::move(r));
      ++done;
      if (progress) progress(done, total);
    }
    e.runs.push_back(std::move(row));
  }
  return e;
}

nlohmann::json toJson(const Evaluation& e, bool perSequence) {
  nlohmann::json j;
  j["tolerance_px"] = e.tolerance;
  j["loose_tolerance_px"] = e.looseTolerance;
  j["sets"] = standardSetNames();
  j["goal_sets"] = goalSetNames();
  j["sequences"] = e.sequences.size();
  j["frames_per_sequence"] = e.sequences.empty() ? 0 : e.sequences.front().frames;
  j["definitions"] = {
      {"success",
       "tracker holds the target on the last frame and is within tolerance of the truth"},
      {"strict", "held and within tolerance on every frame"},
      {"loose", "held on the last frame and within the loose tolerance"},
      {"mean_error_tracked_px", "mean per-frame error over the sequences tracked to the end"},
      {"median_error_px",
       "median per-frame error over all frames where the tracker held the target"},
      {"ms_per_frame", "mean wall time of one update() on one core (OpenCV single-threaded)"}};
  nlohmann::json trackers = nlohmann::json::array();
  for (std::size_t t = 0; t < e.trackers.size(); ++t) {
    nlohmann::json tj;
    tj["id"] = e.trackers[t];
    tj["label"] = e.labels[t];
    tj["all"] = summaryJson(e.summary(t));
    tj["goal"] = summaryJson(e.summary(t, goalSetNames()));
    for (const auto& set : standardSetNames()) tj["sets"][set] = summaryJson(e.summary(t, {set}));
    trackers.push_back(tj);
  }
  j["trackers"] = trackers;
  if (perSequence) {
    nlohmann::json seqs = nlohmann::json::array();
    for (std::size_t q = 0; q < e.sequences.size(); ++q) {
      const SequenceSpec& s = e.sequences[q];
      nlohmann::json sj = {{"name", s.name},
                           {"set", s.set},
                           {"background", s.background},
                           {"feature", s.feature},
                           {"seed", s.seed}};
      for (std::size_t t = 0; t < e.trackers.size(); ++t) {
        const TrackRun& r = e.runs[q][t];
        sj["runs"][e.trackers[t]] = {
            {"success", r.success},
            {"strict", r.strict},
            {"loose", r.loose},
            {"lost_frame", r.lostFrame},
            {"final_error_px",
             std::isfinite(r.finalError) ? nlohmann::json(r.finalError) : nlohmann::json(nullptr)},
            {"max_error_px",
             std::isfinite(r.maxError) ? nlohmann::json(r.maxError) : nlohmann::json(nullptr)}};
      }
      seqs.push_back(sj);
    }
    j["per_sequence"] = seqs;
  }
  return j;
}

std::string markdownTable(const Evaluation& e) {
  std::ostringstream os;
  const auto sets = standardSetNames();
  os << "| tracker |";
  for (const auto& s : sets) os << ' ' << s << " |";
  os << " goal (roll <= 5 deg, 4x) | strict goal | goal within "
     << formatFixedOr(e.looseTolerance, 0, "-")
     << " px | mean err tracked [px] | median err [px] | ms/frame |\n";
  os << "|---|";
  for (std::size_t i = 0; i < sets.size(); ++i) os << "---:|";
  os << "---:|---:|---:|---:|---:|---:|\n";
  auto pct = [](const Summary& s) { return formatFixedOr(100.0 * s.successRate, 0, "-") + "%"; };
  for (std::size_t t = 0; t < e.trackers.size(); ++t) {
    os << "| " << e.labels[t] << " |";
    for (const auto& s : sets) os << ' ' << pct(e.summary(t, {s})) << " |";
    const Summary g = e.summary(t, goalSetNames());
    const Summary all = e.summary(t);
    os << ' ' << pct(g) << " (" << g.success << "/" << g.sequences << ") | "
       << formatFixedOr(100.0 * g.strictRate, 0, "-") << "% | "
       << formatFixedOr(100.0 * g.looseRate, 0, "-") << "% | "
       << formatFixedOr(all.meanErrorTracked, 2, "-") << " | "
       << formatFixedOr(all.medianError, 2, "-") << " | " << formatFixedOr(all.msPerFrame, 3, "-")
       << " |\n";
  }
  return os.str();
}

void savePlot(const Evaluation& e, const std::filesystem::path& path) {
  const auto sets = standardSetNames();
  const auto goal = goalSetNames();
  report::Figure fig(2, 2,
                     "Tracker evaluation: " + std::to_string(e.sequences.size()) +
                         " sequences, success = held and within " +
                         formatFixedOr(e.tolerance, 0, "-") + " px at the last frame");
  report::Plot& bySet = fig.at(0, 0);
  bySet.title("success rate by set")
      .xlabel("1 pan/tilt  2 approach 4x  3 roll 2-5  4 roll 5-10  5 photometric  6 combined")
      .ylabel("tracked to the end [%]")
      .yrange(0.0, 105.0)
      .legend(report::LegendPosition::kBottomLeft);
  report::Plot& speed = fig.at(0, 1);
  speed.title("goal sets (roll <= 5 deg, 4x scale): success vs cost")
      .xlabel("log10(ms per frame, one core)")
      .ylabel("tracked to the end [%]")
      .yrange(0.0, 105.0)
      .legend(report::LegendPosition::kBottomRight);
  report::Plot& held = fig.at(1, 0);
  held.title("goal sets: sequences held within tolerance, frame by frame")
      .xlabel("frame")
      .ylabel("held within tolerance [%]")
      .yrange(0.0, 105.0)
      .legend(report::LegendPosition::kBottomLeft);
  report::Plot& err = fig.at(1, 1);
  err.title("goal sets: median error of held frames")
      .xlabel("frame")
      .ylabel("error [px]")
      .logY(true)
      .legend(report::LegendPosition::kTopLeft);
  err.hline(e.tolerance, "tolerance");
  const int frames = e.sequences.empty() ? 0 : e.sequences.front().frames;
  for (std::size_t t = 0; t < e.trackers.size(); ++t) {
    std::vector<double> xs;
    std::vector<double> ys;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      xs.push_back(static_cast<double>(i + 1));
      ys.push_back(100.0 * e.summary(t, {sets[i]}).successRate);
    }
    bySet.linePoints(e.labels[t], xs, ys);
    const Summary g = e.summary(t, goal);
    const std::vector<double> sx{std::log10(std::max(g.msPerFrame, 1e-4))};
    const std::vector<double> sy{100.0 * g.successRate};
    report::SeriesOptions big;
    big.markerSize = 7;
    speed.points(e.labels[t], sx, sy, big);
    std::vector<double> fx;
    std::vector<double> fheld;
    std::vector<double> fmed;
    for (int k = 0; k < frames; ++k) {
      int n = 0;
      int ok = 0;
      std::vector<double> errs;
      for (std::size_t q = 0; q < e.sequences.size(); ++q) {
        if (!inSets(e.sequences[q].set, goal)) continue;
        const TrackRun& r = e.runs[q][t];
        if (static_cast<std::size_t>(k) >= r.error.size()) continue;
        ++n;
        const auto kk = static_cast<std::size_t>(k);
        if (r.held[kk] && r.error[kk] <= e.tolerance) ++ok;
        if (r.held[kk] && std::isfinite(r.error[kk])) errs.push_back(std::max(r.error[kk], 0.01));
      }
      fx.push_back(k);
      fheld.push_back(n > 0 ? 100.0 * ok / n : std::numeric_limits<double>::quiet_NaN());
      fmed.push_back(k == 0 ? std::numeric_limits<double>::quiet_NaN() : median(errs));
    }
    held.line(e.labels[t], fx, fheld);
    err.line(e.labels[t], fx, fmed);
  }
  fig.save(path, Size{900, 560});
}

}  // namespace vsr::trackeval
