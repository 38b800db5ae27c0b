// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/run_summary.h"

#include <cmath>
#include <sstream>

#include "vsrover/core/format.h"

namespace vsr::simrover {
namespace {

// JSON has no NaN: null instead.
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

nlohmann::json RunSummary::toJson() const {
  nlohmann::json tr = nlohmann::json::array();
  for (const control::Transition& t : transitions) {
    tr.push_back({{"time_s", t.time},
                  {"cycle", t.cycle},
                  {"from", control::supervisorStateName(t.from)},
                  {"to", control::supervisorStateName(t.to)},
                  {"reason", t.reason}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const LossEvent& l : lossEvents) {
    events.push_back({{"time_s", l.time},
                      {"true_range_m", l.trueRange},
                      {"cause", l.cause},
                      {"roll_change_deg", l.rollChangeDeg},
                      {"pitch_change_deg", l.pitchChangeDeg},
                      {"track_error_px", l.trackErrorPx},
                      {"reacquired", l.reacquired}});
  }
  return {{"scenario", scenario},
          {"preset", preset},
          {"reached", reached},
          {"arrived", arrived},
          {"within_range", withinRange},
          {"fixated", fixated},
          {"final_state", finalState},
          {"end_reason", endReason},
          {"start_true_range_m", num(startRange)},
          {"designation_range_m", num(designationRange)},
          {"final_true_range_m", num(finalTrueRange)},
          {"final_estimated_range_m", num(finalEstimatedRange)},
          {"final_ground_distance_m", num(finalGroundDistance)},
          {"fixation_error_px", num(fixationErrorPx)},
          {"fixation_error_px_128x120", num(fixationError128)},
          {"tracking_error_px", num(trackingErrorPx)},
          {"max_tracking_error_px", num(maxTrackingErrorPx)},
          {"distance_driven_m", distanceDriven},
          {"sim_time_s", simTime},
          {"drive_time_s", driveTime},
          {"mean_speed_mps", num(meanSpeed)},
          {"wall_time_s", wallTime},
          {"max_roll_deg", maxRollDeg},
          {"max_pitch_deg", maxPitchDeg},
          {"cycles", cycles},
          {"losses", losses},
          {"loss_events", events},
          {"reacquisitions", reacquisitions},
          {"range_measurements", rangeMeasurements},
          {"range_failures", rangeFailures},
          {"transitions", tr}};
}

std::string RunSummary::briefReport() const {
  std::ostringstream s;
  s << scenario << " (" << preset << "): " << (reached ? "REACHED" : "NOT REACHED") << ", "
    << finalState << " after " << formatFixedOr(simTime, 1, "n/a") << " s, "
    << formatFixedOr(distanceDriven, 2, "n/a") << " m driven ("
    << formatFixedOr(meanSpeed * 100.0, 1, "n/a") << " cm/s)\n"
    << "  final range " << formatFixedOr(finalTrueRange, 2, "n/a") << " m true, "
    << formatFixedOr(finalEstimatedRange, 2, "n/a") << " m estimated\n"
    << "  fixation error " << formatFixedOr(fixationErrorPx, 1, "n/a") << " px ("
    << formatFixedOr(fixationError128, 2, "n/a") << " px at 128x120), tracker error "
    << formatFixedOr(trackingErrorPx, 1, "n/a") << " px\n"
    << "  losses " << losses << ", re-acquisitions " << reacquisitions << ", transitions "
    << transitions.size();
  if (!endReason.empty()) s << "\n  end: " << endReason;
  return s.str();
}

}  // namespace vsr::simrover
