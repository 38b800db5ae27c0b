// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/supervisor.h"

#include "option_checks.h"

#include "vsrover/core/format.h"

namespace vsr::control {

std::string supervisorStateName(SupervisorState s) {
  switch (s) {
    case SupervisorState::kIdle: return "idle";
    case SupervisorState::kDesignated: return "designated";
    case SupervisorState::kFixating: return "fixating";
    case SupervisorState::kApproaching: return "approaching";
    case SupervisorState::kArrived: return "arrived";
    case SupervisorState::kLost: return "lost";
    case SupervisorState::kSearching: return "searching";
    case SupervisorState::kReacquired: return "reacquired";
    case SupervisorState::kAborted: return "aborted";
  }
  return "unknown";
}

void SupervisorOptions::validate() const {
  const std::string c = "supervisor";
  detail::inRange(c, "fixate_tolerance_px", fixateTolerancePx, 0.0, 1000.0);
  detail::atLeast(c, "fixate_cycles", fixateCycles, 1);
  detail::inRange(c, "fixate_timeout", fixateTimeout, 1e-3, 1e6);
  detail::inRange(c, "search_timeout", searchTimeout, 1e-3, 1e6);
  detail::atLeast(c, "max_losses", maxLosses, 1);
  detail::inRange(c, "max_time", maxTime, 1e-3, 1e7);
}

Supervisor::Supervisor(const SupervisorOptions& options) : options_(options) {
  options_.validate();
}

bool Supervisor::finished() const {
  return state_ == SupervisorState::kArrived || state_ == SupervisorState::kAborted;
}

void Supervisor::go(SupervisorState to, double time, long cycle, const std::string& reason) {
  log_.push_back(Transition{time, cycle, state_, to, reason});
  state_ = to;
  stateSince_ = time;
  centredCycles_ = 0;
}

void Supervisor::designate(double time, long cycle, const std::string& what) {
  designatedAt_ = time;
  losses_ = 0;
  reacquisitions_ = 0;
  go(SupervisorState::kDesignated, time, cycle, what);
}

void Supervisor::refuse(double time, long cycle, const std::string& why) {
  go(SupervisorState::kAborted, time, cycle, "designation refused: " + why);
}

void Supervisor::approach(double /*time*/, long /*cycle*/) {
  approachCommanded_ = true;
}

void Supervisor::abort(double time, long cycle, const std::string& why) {
  if (finished()) return;
  go(SupervisorState::kAborted, time, cycle, why);
}

SupervisorState Supervisor::update(const SupervisorInput& in) {
  using S = SupervisorState;
  if (state_ == S::kIdle || finished()) return state_;
  const double t = in.time;
  if (t - designatedAt_ > options_.maxTime) {
    go(S::kAborted, t, in.cycle,
       "time limit: " + formatNumber(options_.maxTime) + " s since the designation");
    return state_;
  }
  const bool approach = approachCommanded_ || options_.autoApproach;
  const auto centred = [&] {
    centredCycles_ =
        in.tracking && in.gazeErrorPx <= options_.fixateTolerancePx ? centredCycles_ + 1 : 0;
    return centredCycles_ >= options_.fixateCycles;
  };
  const auto loseTarget = [&](const char* during) {
    ++losses_;
    if (losses_ > options_.maxLosses) {
      go(S::kAborted, t, in.cycle,
         "lost the target " + std::to_string(losses_) + " times (limit " +
             std::to_string(options_.maxLosses) + ")");
    } else {
      go(S::kLost, t, in.cycle,
         std::string("tracker lost the target while ") + during + ": base stopped");
    }
  };

  switch (state_) {
    case S::kDesignated: go(S::kFixating, t, in.cycle, "centring the designated feature"); break;
    case S::kFixating:
      if (in.lost) {
        loseTarget("fixating");
      } else if (centred() && in.haveRange && approach) {
        go(S::kApproaching, t, in.cycle,
           "fixated within " + formatNumber(options_.fixateTolerancePx) + " px for " +
               std::to_string(options_.fixateCycles) + " cycles, range known");
      } else if (centredCycles_ == 0 && t - stateSince_ > options_.fixateTimeout) {
        go(S::kAborted, t, in.cycle,
           "not fixated within " + formatNumber(options_.fixateTimeout) + " s (error " +
               formatNumber(in.gazeErrorPx) + " px)");
      }
      break;
    case S::kApproaching:
      if (in.lost) {
        loseTarget("approaching");
      } else if (in.stop) {
        go(S::kArrived, t, in.cycle, in.stopReason);
      }
      break;
    case S::kLost:
      if (in.tracking) {
        ++reacquisitions_;
        go(S::kReacquired, t, in.cycle, "re-acquired at once");
      } else {
        go(S::kSearching, t, in.cycle, "expanding search pattern with the head");
      }
      break;
    case S::kSearching:
      if (in.tracking) {
        ++reacquisitions_;
        go(S::kReacquired, t, in.cycle,
           "re-acquired after " + formatNumber(t - stateSince_) + " s of search");
      } else if (t - stateSince_ > options_.searchTimeout) {
        go(S::kAborted, t, in.cycle,
           "search found nothing in " + formatNumber(options_.searchTimeout) + " s");
      }
      break;
    case S::kReacquired:
      if (in.lost) {
        loseTarget("re-centring");
      } else if (centred()) {
        if (approach && in.haveRange) {
          go(S::kApproaching, t, in.cycle, "re-centred: driving on");
        } else {
          go(S::kFixating, t, in.cycle, "re-centred");
        }
      } else if (t - stateSince_ > options_.fixateTimeout) {
        go(S::kAborted, t, in.cycle,
           "not re-centred within " + formatNumber(options_.fixateTimeout) + " s");
      }
      break;
    case S::kIdle:
    case S::kArrived:
    case S::kAborted: break;
  }
  return state_;
}

}  // namespace vsr::control
