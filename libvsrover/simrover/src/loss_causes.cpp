// SPDX-License-Identifier: GPL-2.0-or-later
#include "loss_causes.h"

#include <algorithm>

namespace vsr::simrover {

using S = control::SupervisorState;

LossEvent LossRecorder::judge(const TelemetryRow& row, const sim::Truth& t, bool hidden) const {
  LossEvent e;
  e.time = t.time;
  e.trueRange = t.range;
  double rmin = row.rollDeg, rmax = row.rollDeg, pmin = row.pitchDeg, pmax = row.pitchDeg;
  double before = 0.0;
  for (const Sample& s : recent_) {
    rmin = std::min(rmin, s.roll);
    rmax = std::max(rmax, s.roll);
    pmin = std::min(pmin, s.pitch);
    pmax = std::max(pmax, s.pitch);
  }
  for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
    if (it->tracked) {
      before = it->trackError;
      break;
    }
  }
  e.rollChangeDeg = rmax - rmin;
  e.pitchChangeDeg = pmax - pmin;
  e.trackErrorPx = before;
  if (hidden) {
    e.cause = "target hidden (drill)";
  } else if (before > 16.0) {
    e.cause = "false match";  // the tracker had left the target before it was lost
  } else if (!t.left.inImage || !t.left.inFront) {
    e.cause = "out of view";
  } else if (!t.left.visible.value_or(true)) {
    e.cause = "occluded";
  } else if (e.rollChangeDeg > 1.0 || e.pitchChangeDeg > 1.5) {
    e.cause = "chassis jolt";
  } else {
    e.cause = "correlation decay";
  }
  return e;
}

void LossRecorder::update(const control::CycleRecord& rec, const TelemetryRow& row,
                          const sim::Truth& t, bool hidden) {
  if (rec.state == S::kLost && previous_ != S::kLost) events_.push_back(judge(row, t, hidden));
  if (rec.state == S::kReacquired && previous_ != S::kReacquired && !events_.empty()) {
    events_.back().reacquired = true;
  }
  recent_.push_back(
      Sample{t.time, row.rollDeg, row.pitchDeg, row.trackErrorPx,
             rec.track.state == TrackState::kTracking || rec.track.state == TrackState::kWeak});
  while (!recent_.empty() && recent_.front().time < t.time - 2.0) recent_.pop_front();
  previous_ = rec.state;
}

}  // namespace vsr::simrover
