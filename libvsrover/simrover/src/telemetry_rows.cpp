// SPDX-License-Identifier: GPL-2.0-or-later
#include "telemetry_rows.h"

#include <cmath>
#include <limits>

#include "vsrover/core/units.h"
#include "vsrover/report/csv_writer.h"

namespace vsr::simrover {

TelemetryRow telemetryRow(const control::CycleRecord& rec, const sim::Truth& t,
                          const Point2d& desired) {
  TelemetryRow r;
  r.time = t.time;
  r.cycle = rec.cycle;
  r.state = control::supervisorStateName(rec.state);
  r.x = t.chassis.x;
  r.y = t.chassis.y;
  r.z = t.chassis.z;
  r.yawDeg = t.chassis.yaw * kDegPerRad;
  r.pitchDeg = t.chassis.pitch * kDegPerRad;
  r.rollDeg = t.chassis.roll * kDegPerRad;
  r.panDeg = t.pan * kDegPerRad;
  r.tiltDeg = t.tilt * kDegPerRad;
  r.trackState = trackStateName(rec.track.state);
  r.trackLevel = trackLevelName(rec.track.level);
  r.score = rec.track.score;
  r.refreshed = rec.track.refreshed;
  r.anchored = rec.track.anchored;
  r.bankSearched = rec.track.bankSearched;
  r.wholeImageSearched = rec.track.wholeImageSearched;
  r.scale = rec.track.scale;
  r.trackRollDeg = rec.track.rollDeg;
  r.rollHintDeg = rec.rollHintDeg;
  r.hintU = rec.motionHint.x;
  r.hintV = rec.motionHint.y;
  r.trackU = rec.track.position.x;
  r.trackV = rec.track.position.y;
  r.trueU = t.left.pixel.x;
  r.trueV = t.left.pixel.y;
  r.visible = t.left.inImage && t.left.inFront && t.left.visible.value_or(true);
  r.trackErrorPx = std::hypot(r.trackU - r.trueU, r.trackV - r.trueV);
  r.fixationErrorPx = std::hypot(r.trueU - desired.x, r.trueV - desired.y);
  r.rangeMeasured = rec.rangeMeasured;
  r.rangeStatus = rec.rangeStatus.substr(0, rec.rangeStatus.find(':'));
  r.rangeMeasuredM = rec.rangeValid ? rec.rangeMeasuredM : std::numeric_limits<double>::quiet_NaN();
  r.rangeUsed = rec.range;
  r.rangeSigma = rec.rangeSigma;
  r.tiltRange = rec.tiltRange;
  r.trueRange = t.range;
  r.vCmd = rec.sent.v;
  r.wCmd = rec.sent.w;
  r.panRateCmd = rec.sent.panRate;
  r.tiltRateCmd = rec.sent.tiltRate;
  r.v = t.drive.v;
  r.w = t.drive.w;
  r.odometer = t.odometer;
  r.limited = rec.limited.describe();
  return r;
}

void writeTelemetryCsv(const std::filesystem::path& file, const std::vector<TelemetryRow>& rows) {
  report::CsvWriter csv(file,
                        {"t_s",
                         "cycle",
                         "state",
                         "x_m",
                         "y_m",
                         "z_m",
                         "yaw_deg",
                         "pitch_deg",
                         "roll_deg",
                         "pan_deg",
                         "tilt_deg",
                         "track_state",
                         "track_level",
                         "score",
                         "refreshed",
                         "anchored",
                         "bank_search",
                         "whole_image_search",
                         "scale",
                         "track_roll_deg",
                         "roll_hint_deg",
                         "hint_u",
                         "hint_v",
                         "track_u",
                         "track_v",
                         "true_u",
                         "true_v",
                         "visible",
                         "track_error_px",
                         "fixation_error_px",
                         "range_measured",
                         "range_status",
                         "range_measured_m",
                         "range_used_m",
                         "range_sigma_m",
                         "tilt_range_m",
                         "true_range_m",
                         "v_cmd",
                         "w_cmd",
                         "pan_rate_cmd",
                         "tilt_rate_cmd",
                         "v",
                         "w",
                         "odometer_m",
                         "limited"},
                        report::CsvOptions{.decimals = 5, .flushEachRow = false});
  for (const TelemetryRow& r : rows) {
    csv.row(r.time, r.cycle, r.state, r.x, r.y, r.z, r.yawDeg, r.pitchDeg, r.rollDeg, r.panDeg,
            r.tiltDeg, r.trackState, r.trackLevel, r.score, r.refreshed ? 1 : 0, r.anchored ? 1 : 0,
            r.bankSearched ? 1 : 0, r.wholeImageSearched ? 1 : 0, r.scale, r.trackRollDeg,
            r.rollHintDeg, r.hintU, r.hintV, r.trackU, r.trackV, r.trueU, r.trueV,
            r.visible ? 1 : 0, r.trackErrorPx, r.fixationErrorPx, r.rangeMeasured ? 1 : 0,
            r.rangeStatus, r.rangeMeasuredM, r.rangeUsed, r.rangeSigma, r.tiltRange, r.trueRange,
            r.vCmd, r.wCmd, r.panRateCmd, r.tiltRateCmd, r.v, r.w, r.odometer, r.limited);
  }
  csv.close();
}

}  // namespace vsr::simrover
