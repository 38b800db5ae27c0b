// SPDX-License-Identifier: GPL-2.0-or-later
// One run of the set, step by step: start the processes in order and wait for each, designate
// the target (again when the servo's first frame came after the click), wait for arrival or
// failure, measure the end, keep the set running if asked, tear it down by pid. Each step
// records in the summary why it stopped.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "children.h"
#include "command_lines.h"
#include "format.h"
#include "launch.h"
#include "observer.h"
#include "preparation.h"

#include "vsrover/transport/participant.h"

namespace vsr::launch {

class LaunchRun {
 public:
  /// Joins the domain; nothing starts yet. \p wall0: when the launch began (for setupTime).
  LaunchRun(const LaunchOptions& options, const LaunchPlan& plan, const RunFolder& folder,
            Clock::time_point wall0);

  /// vsr-world, then (once its truth is seen) the devices and vsr-servo, then waits for the
  /// servo's first status with the camera info. False (the summary says why) on a signal, a
  /// process that ended, or a time-out.
  bool startProcesses(const CommandLines& lines);
  /// Designates the scenario's target where the truth shows it in the left image. False when
  /// it is not in the image.
  bool designate();
  /// Until the servo arrived and settled, aborted or refused the designation, the time limits,
  /// a signal or a process that ended; with a progress bar on the true range.
  void waitForArrivalOrFailure();
  /// The end's numbers into the summary (the rover stands, or still approaches).
  void measure();
  /// Until a signal (or a process that ended): --keep-running and --no-designate.
  void keepRunning();
  /// Ends every process by pid, the controller first; a non-zero exit code fails the run.
  void tearDown();

  [[nodiscard]] const LaunchSummary& summary() const { return sum_; }

 private:
  void fail(const std::string& why);
  // A signal or a process that ended: records why and returns true.
  bool interrupted();
  // Polls until pred() (true), or interrupted() or the time-out (false, recorded).
  bool waitFor(const std::function<bool()>& pred, double timeout, const std::string& what);
  // What the status says of the current designation; true when the run ends with it.
  bool designationEnded(const robot::ServoStatus& s, std::optional<double>& arrivedAt);
  // Designates again on the current image; false after five tries or with the target gone.
  bool redesignate(const robot::ServoStatus& s);
  // The simulated and wall-clock limits; true (recorded, the servo cancelled) when one passed.
  bool outOfTime(const robot::ServoStatus& s);

  const LaunchOptions& options_;
  const LaunchPlan& plan_;
  transport::Participant participant_;
  Observer obs_;
  Children children_;
  LaunchSummary sum_;
  Clock::time_point wall0_;
  Clock::time_point wallDesignated_;
  double t0_ = 0.0;  // simulated time of the designation
  double odometer0_ = 0.0;
  std::uint32_t id_ = 1;
  int redesignations_ = 0;
};

}  // namespace vsr::launch
