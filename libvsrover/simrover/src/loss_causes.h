// SPDX-License-Identifier: GPL-2.0-or-later
// Why the closed loop lost its target, from ground truth: each loss (the supervisor entering
// `lost`) gets the cause LossEvent::cause names, judged from the last two seconds of the run;
// a later entry into `reacquired` marks it re-acquired.
#pragma once

#include <deque>
#include <vector>

#include "vsrover/control/servo.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/simrover/run_summary.h"
#include "vsrover/simrover/telemetry.h"

namespace vsr::simrover {

class LossRecorder {
 public:
  /// \p state: the supervisor's state before the first cycle recorded.
  explicit LossRecorder(control::SupervisorState state) : previous_(state) {}
  /// After every cycle: \p rec and its row \p row, the frame's ground truth \p t, and whether
  /// the target is hidden by the drill (RunOptions::hideTargetAt).
  void update(const control::CycleRecord& rec, const TelemetryRow& row, const sim::Truth& t,
              bool hidden);
  /// The losses so far, in order.
  [[nodiscard]] const std::vector<LossEvent>& events() const { return events_; }

 private:
  // What the last two seconds showed, for judging causes.
  struct Sample {
    double time = 0.0;
    double roll = 0.0;  // deg
    double pitch = 0.0;
    double trackError = 0.0;  // px
    bool tracked = false;     // tracking or weak
  };
  [[nodiscard]] LossEvent judge(const TelemetryRow& row, const sim::Truth& t, bool hidden) const;

  control::SupervisorState previous_;
  std::deque<Sample> recent_;
  std::vector<LossEvent> events_;
};

}  // namespace vsr::simrover
