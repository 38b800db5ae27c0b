// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The console's view of the rover: what has come down the link (downlink.h) and what the page
/// shows of it. The latest left frame, the servo's status and a history of its score, range
/// and state, the head's angles, the simulator's truth and the trajectory it traces, the
/// nodes' parameter answers, an on-board sequence's panorama frames and reports, what became of
/// the designation sent last, the operator's notices (notices.h: what became of each command)
/// and the console's log.
///
/// It holds only what came down: nothing here is newer than the downlink delay allows. The
/// view keeps its time series bounded: a status point at most every 0.2 s of rover time (and on
/// every state change), a trajectory point every 0.5 s; a series longer than the history limit
/// drops its oldest quarter.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsrover/console/downlink.h"
#include "vsrover/console/notices.h"

namespace vsr::console {

/// The latest frame and the tracked template's window in it (full-image pixels).
struct TemplateWindow {
  std::string jpeg;  ///< The frame, JPEG-encoded.
  double u = 0.0;    ///< Tracked pixel, column.
  double v = 0.0;    ///< Tracked pixel, row.
  int width = 64;    ///< Template width in the frame (pixels).
  int height = 60;   ///< Template height in the frame (pixels).
};

/// See the file comment. Not thread-safe: the console locks around it.
class RoverView {
 public:
  /// Keeps at most \p historyLimit points per time series (ConsoleOptions::historyLimit).
  explicit RoverView(int historyLimit);

  /// Takes an item that came down the link at console time \p now (s): shows it, logs what
  /// changed (a new servo message, a parameter revision, a panorama frame, a report).
  void deliver(Down&& item, double now);
  /// Adds a line to the log at console time \p now; \p source is "console", "link" or "rover".
  /// The log keeps the latest 1500 .. 2000 lines.
  void log(double now, const std::string& source, const std::string& text);
  /// Records the designation (or sequence) the console sent last, pending until a servo status
  /// message about "designation <id>" comes down: then accepted, or refused with the message.
  /// \p action: "fixate", "approach" or "sequence".
  void designationSent(std::uint32_t id, double u, double v, double stamp,
                       const std::string& action);

  /// The operator's notices (notices.h): the console posts them; what comes down tells the view
  /// what became of the commands they are about (the await* calls).
  [[nodiscard]] NoticeBoard& notices() { return notices_; }
  /// The operator's notices.
  [[nodiscard]] const NoticeBoard& notices() const { return notices_; }
  /// Notice \p notice learns its outcome from the servo's first status message about
  /// "designation <id>": "designation <id> accepted: ..." accepts it, "... refused: ..." and
  /// "... ignored: ..." refuse it; the notice then reads the servo's message as it came down.
  void awaitDesignation(std::uint32_t id, std::uint64_t notice);
  /// Notice \p notice learns its outcome from \p node's answer to its parameter revision
  /// \p revision: "rover: NODE parameters revision R accepted, in force" or "rover: NODE
  /// parameters revision R refused: WHY", with \p what in parentheses after R when not empty.
  /// \p refusalOnly: only a refusal changes the notice (a sequence learns its acceptance from
  /// the servo's answer to its designation).
  void awaitParameterAnswer(const std::string& node, std::uint32_t revision, std::uint64_t notice,
                            const std::string& what, bool refusalOnly);
  /// Notice \p notice, the head command \p label to (\p pan, \p tilt) (rad), learns its outcome
  /// from the pan-tilt's status that comes down: refused ("LABEL: refused by the pan-tilt:
  /// WHY") once its rejected count exceeds the one in \p before (its status when the command
  /// was written), or its dropped count does; accepted once its accepted count does while it
  /// holds a position target at those angles.
  void awaitHeadAnswer(std::uint64_t notice, const std::string& label, double pan, double tilt,
                       const transport::HeadStatusReport& before);

  /// The latest servo status that came down (none before the first).
  [[nodiscard]] const std::optional<robot::ServoStatus>& status() const { return status_; }
  /// The latest left frame that came down (empty JPEG before the first).
  [[nodiscard]] const DownImage& image() const { return image_; }
  /// How many frames came down (0: none yet).
  [[nodiscard]] std::uint64_t imageSeq() const { return imageSeq_; }
  /// The panorama frames that came down, in order.
  [[nodiscard]] const std::vector<DownPanorama>& panorama() const { return panorama_; }

  /// The page's view of the rover (the rover part of GET /api/state): image, status, head,
  /// history and trajectory (points after rover time \p since only), truth, parameters (the
  /// servo's with the fields the page edits), designation, notices (NoticeBoard::toJson),
  /// panorama, reports and the latest 200 log lines. Values that are not finite are null.
  [[nodiscard]] nlohmann::json toJson(double since) const;
  /// The latest simulator truth that came down (null before one): GET /api/truth.
  [[nodiscard]] nlohmann::json truthJson() const;
  /// The latest frame and the template's window in it, sized from the servo's parameters in
  /// force (template_size in tracker pixels, scaled by the subsampling); none while nothing is
  /// tracked or before a frame.
  [[nodiscard]] std::optional<TemplateWindow> templateWindow() const;

  /// The fields of the servo's parameters that the page edits, read from the YAML it echoes
  /// (stop_distance, max_speed, dog, template_size, subsample, min_score, refresh_policy);
  /// an empty object for text that is not YAML.
  [[nodiscard]] static nlohmann::json servoFields(const std::string& yaml);

 private:
  void deliverStatus(const robot::ServoStatus& s, double now);
  void deliverAnswer(DownAnswer&& a, double now);
  void deliverTruth(const transport::SimTruth& t);
  void deliverHeadStatus(const transport::HeadStatusReport& r, double now);
  void append(nlohmann::json& series, const nlohmann::json& point) const;

  // A notice waiting for a parameter answer, and one waiting for the pan-tilt.
  struct ParameterAwait {
    std::string node;
    std::uint32_t revision = 0;
    std::uint64_t notice = 0;
    std::string what;
    bool refusalOnly = false;
  };
  struct HeadAwait {
    std::uint64_t notice = 0;
    std::string label;
    double pan = 0.0;
    double tilt = 0.0;
    transport::HeadStatusReport before;
  };

  int historyLimit_;
  DownImage image_;
  std::uint64_t imageSeq_ = 0;
  std::optional<robot::ServoStatus> status_;
  std::optional<transport::SimTruth> truth_;
  std::optional<robot::HeadState> head_;
  std::map<std::string, transport::ParameterAnswer> answers_;
  nlohmann::json servoFields_ = nlohmann::json::object();  // of answers_["servo"], read once
  std::vector<DownPanorama> panorama_;
  std::vector<std::string> reports_;
  nlohmann::json history_;
  nlohmann::json trajectory_;
  std::vector<nlohmann::json> log_;
  std::uint32_t lastDesignationSent_ = 0;
  nlohmann::json designation_ = nlohmann::json::object();
  NoticeBoard notices_;
  std::map<std::uint32_t, std::uint64_t> designationAwaits_;  // designation id -> notice
  std::vector<ParameterAwait> parameterAwaits_;
  std::vector<HeadAwait> headAwaits_;
  double lastHistoryT_ = -1e300;
  double lastTrajectoryT_ = -1e300;
};

}  // namespace vsr::console
