// SPDX-License-Identifier: GPL-2.0-or-later
// The launch's summary: OUT/summary.json and the lines vsr-launch prints.
#include <sstream>

#include "format.h"
#include "launch.h"

namespace vsr::launch {

nlohmann::json LaunchSummary::toJson() const {
  nlohmann::json procs = nlohmann::json::array();
  for (const ProcessRecord& p : processes) {
    procs.push_back({{"name", p.name},
                     {"pid", p.pid},
                     {"log", p.log.string()},
                     {"stdout", p.out.string()},
                     {"exit_code", p.exitCode}});
  }
  return {{"scenario", scenario},
          {"preset", preset},
          {"time_mode", timeMode},
          {"reached", reached},
          {"arrived", arrived},
          {"failed", failed},
          {"final_state", finalState},
          {"end_reason", endReason},
          {"last_message", lastMessage},
          {"start_true_range_m", num(startTrueRange)},
          {"final_true_range_m", num(finalTrueRange)},
          {"final_estimated_range_m", num(finalEstimatedRange)},
          {"final_ground_distance_m", num(finalGroundDistance)},
          {"distance_driven_m", num(distanceDriven)},
          {"fixation_error_px", num(fixationErrorPx)},
          {"tracking_error_px", num(trackingErrorPx)},
          {"sim_time_s", num(simTime)},
          {"wall_time_s", num(wallTime)},
          {"setup_time_s", num(setupTime)},
          {"cycles", cycles},
          {"loop_rate_hz", num(loopRate)},
          {"real_time_factor", num(realTimeFactor)},
          {"events", events},
          {"processes", procs}};
}

std::string LaunchSummary::briefReport() const {
  std::ostringstream s;
  s << scenario << " (" << preset << ", " << timeMode
    << ", across processes): " << (reached ? "REACHED" : "NOT REACHED") << ", " << finalState
    << " after " << formatFixedOr(simTime, 1, "n/a") << " s simulated, "
    << formatFixedOr(distanceDriven, 2, "n/a") << " m driven\n"
    << "  final range " << formatFixedOr(finalTrueRange, 2, "n/a") << " m true, "
    << formatFixedOr(finalEstimatedRange, 2, "n/a") << " m estimated; fixation error "
    << formatFixedOr(fixationErrorPx, 1, "n/a") << " px, tracker error "
    << formatFixedOr(trackingErrorPx, 1, "n/a") << " px\n"
    << "  " << cycles << " control cycles in " << formatFixedOr(wallTime, 1, "n/a") << " s wall ("
    << formatFixedOr(loopRate, 1, "n/a") << " cycles/s, " << formatFixedOr(realTimeFactor, 2, "n/a")
    << "x real time; setup " << formatFixedOr(setupTime, 1, "n/a") << " s)\n"
    << "  end: " << endReason;
  for (const ProcessRecord& p : processes) {
    s << "\n  " << p.name << " pid " << p.pid << " exit " << p.exitCode << "  log "
      << p.log.string();
  }
  return s.str();
}

}  // namespace vsr::launch
