// SPDX-License-Identifier: GPL-2.0-or-later
#include "run_report.h"

#include <sstream>

#include "fixed_text.h"

namespace vsr::simrover {

std::string markdownReport(const RunSummary& s, const sim::Scenario& scenario,
                           const RunOptions& o) {
  std::ostringstream m;
  m << "# " << s.scenario << " with the " << s.preset << " controller\n\n";
  if (!scenario.description.empty()) m << scenario.description << "\n\n";
  if (!scenario.paper.empty()) m << "The paper: " << scenario.paper << ".\n\n";
  m << "**" << (s.reached ? "Reached" : "Not reached") << "**: " << s.finalState << " after "
    << fixedOrNa(s.simTime, 1) << " s of simulated time (" << fixedOrNa(s.wallTime, 1)
    << " s of computing).\n\n";
  m << "| measure | value | goal |\n| --- | --- | --- |\n";
  m << "| final true range (cameras to the designated point) | " << fixedOrNa(s.finalTrueRange)
    << " m | < " << fixedOrNa(o.goalRange, 1) << " m |\n";
  m << "| final estimated range | " << fixedOrNa(s.finalEstimatedRange) << " m | |\n";
  m << "| final fixation error (designated point vs image centre) | "
    << fixedOrNa(s.fixationErrorPx, 1) << " px = " << fixedOrNa(s.fixationError128)
    << " px at 128x120 | < " << fixedOrNa(o.goalFixationPx, 0) << " px at 128x120 |\n";
  m << "| tracker error at the end (tracked vs true pixel) | " << fixedOrNa(s.trackingErrorPx, 1)
    << " px | |\n";
  m << "| range at designation: true / estimated | " << fixedOrNa(s.startRange) << " / "
    << fixedOrNa(s.designationRange) << " m | |\n";
  m << "| distance driven | " << fixedOrNa(s.distanceDriven) << " m | |\n";
  m << "| mean speed while approaching | " << fixedOrNa(s.meanSpeed * 100.0, 1) << " cm/s | |\n";
  m << "| largest chassis roll / pitch | " << fixedOrNa(s.maxRollDeg, 1) << " / "
    << fixedOrNa(s.maxPitchDeg, 1) << " deg | |\n";
  m << "| target losses / re-acquisitions | " << s.losses << " / " << s.reacquisitions << " | |\n";
  m << "| stereo range measurements (failed) | " << s.rangeMeasurements << " (" << s.rangeFailures
    << ") | |\n\n";
  if (!s.lossEvents.empty()) {
    m << "## Losses\n\n| time (s) | true range (m) | cause (from ground truth) | re-acquired |\n"
      << "| --- | --- | --- | --- |\n";
    for (const LossEvent& e : s.lossEvents) {
      m << "| " << fixedOrNa(e.time, 1) << " | " << fixedOrNa(e.trueRange) << " | " << e.cause
        << " | " << (e.reacquired ? "yes" : "no") << " |\n";
    }
    m << "\n";
  }
  m << "## State transitions\n\n| time (s) | from | to | reason |\n| --- | --- | --- | --- |\n";
  for (const control::Transition& t : s.transitions) {
    m << "| " << fixedOrNa(t.time, 1) << " | " << control::supervisorStateName(t.from) << " | "
      << control::supervisorStateName(t.to) << " | " << t.reason << " |\n";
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
