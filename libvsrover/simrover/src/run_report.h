// SPDX-License-Identifier: GPL-2.0-or-later
// report.md of a closed-loop run: the run for people, beside its figures.
#pragma once

#include <string>

#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/closed_loop.h"

namespace vsr::simrover {

/// Markdown: the outcome, the measures against the goals of \p o, the losses with their causes,
/// the state transitions, and (with o.plots) the figures.
[[nodiscard]] std::string markdownReport(const RunSummary& s, const sim::Scenario& scenario,
                                         const RunOptions& o);

}  // namespace vsr::simrover
