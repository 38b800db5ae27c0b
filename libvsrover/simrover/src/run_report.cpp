// SPDX-License-Identifier: GPL-2.0-or-later
#include "run_report.h"

#include <sstream>

#include "vsrover/core/format.h"

namespace vsr::simrover {

std::string markdownReport(const RunSummary& s, const sim::Scenario& scenario,
                           const RunOptions& o) {
  std::ostringstream m;
  m << "# " << s.scenario << " with the " << s.preset << " controller\n\n";
  if (!scenario.description.empty()) m << scenario.description << "\n\n";
  if (!scenario.paper.empty()) m << "The paper: " << scenario.paper << ".\n\n";
  m << "**" << (s.reached ? "Reached" : "Not reached") << "**: " << s.finalState << " after "
    << formatFixedOr(s.simTime, 1, "n/a") << " s of simulated time ("
    << formatFixedOr(s.wallTime, 1, "n/a") << " s of computing).\n\n";
  m << "| measure | value | goal |\n| --- | --- | --- |\n";
  m << "| final true range (cameras to the designated point) | "
    << formatFixedOr(s.finalTrueRange, 2, "n/a") << " m | < "
    << formatFixedOr(o.goalRange, 1, "n/a") << " m |\n";
  m << "| final estimated range | " << formatFixedOr(s.finalEstimatedRange, 2, "n/a") << " m | |\n";
  m << "| final fixation error (designated point vs image centre) | "
    << formatFixedOr(s.fixationErrorPx, 1, "n/a")
    << " px = " << formatFixedOr(s.fixationError128, 2, "n/a") << " px at 128x120 | < "
    << formatFixedOr(o.goalFixationPx, 0, "n/a") << " px at 128x120 |\n";
  m << "| tracker error at the end (tracked vs true pixel) | "
    << formatFixedOr(s.trackingErrorPx, 1, "n/a") << " px | |\n";
  m << "| range at designation: true / estimated | " << formatFixedOr(s.startRange, 2, "n/a")
    << " / " << formatFixedOr(s.designationRange, 2, "n/a") << " m | |\n";
  m << "| distance driven | " << formatFixedOr(s.distanceDriven, 2, "n/a") << " m | |\n";
  m << "| mean speed while approaching | " << formatFixedOr(s.meanSpeed * 100.0, 1, "n/a")
    << " cm/s | |\n";
  m << "| largest chassis roll / pitch | " << formatFixedOr(s.maxRollDeg, 1, "n/a") << " / "
    << formatFixedOr(s.maxPitchDeg, 1, "n/a") << " deg | |\n";
  m << "| target losses / re-acquisitions | " << s.losses << " / " << s.reacquisitions << " | |\n";
  m << "| stereo range measurements (failed) | " << s.rangeMeasurements << " (" << s.rangeFailures
    << ") | |\n\n";
  if (!s.lossEvents.empty()) {
    m << "## Losses\n\n| time (s) | true range (m) | cause (from ground truth) | re-acquired |\n"
      << "| --- | --- | --- | --- |\n";
    for (const LossEvent& e : s.lossEvents) {
      m << "| " << formatFixedOr(e.time, 1, "n/a") << " | " << formatFixedOr(e.trueRange, 2, "n/a")
        << " | " << e.cause << " | " << (e.reacquired ? "yes" : "no") << " |\n";
    }
    m << "\n";
  }
  m << "## State transitions\n\n| time (s) | from | to | reason |\n| --- | --- | --- | --- |\n";
  for (const control::Transition& t : s.transitions) {
    m << "| " << formatFixedOr(t.time, 1, "n/a") << " | " << control::supervisorStateName(t.from)
      << " | " << control::supervisorStateName(t.to) << " | " << t.reason << " |\n";
  }
  if (o.plots) {
    m << "\n## Figures\n\n"
      << "Path over the scene map (the paper's Figure 9):\n\n![trajectory](trajectory.png)\n\n"
      << "Correlation peak per iteration (Figure 8):\n\n![correlation](correlation.png)\n\n"
      << "Estimated vs true range (Figure 7):\n\n![range](range.png)\n\n"
      << "Peak location in the image during the motion (Figure 10):\n\n![image "
         "track](image_track.png)\n\n"
      << "Commands and head angles:\n\n![commands](commands.png)\n";
  }
  m << "\nFiles: `summary.json` (this, as numbers), `telemetry.csv` (every control cycle), "
       "`options.yaml` (the controller options), `calibration.yaml` (the stereo calibration).\n";
  return m.str();
}

}  // namespace vsr::simrover
