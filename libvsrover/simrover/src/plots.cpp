// SPDX-License-Identifier: GPL-2.0-or-later
#include "plots.h"

#include <cmath>
#include <limits>

#include "vsrover/core/numbers.h"
#include "vsrover/report/figure.h"
#include "vsrover/report/overlay.h"
#include "vsrover/report/plot.h"
#include "vsrover/report/png.h"

namespace vsr::simrover {
namespace {

report::SeriesOptions small(report::Rgb color, int marker = 2) {
  report::SeriesOptions o;
  o.color = color;
  o.markerSize = marker;
  o.lineWidth = 2;
  return o;
}

}  // namespace

void writePlots(const std::filesystem::path& dir, const PlotContext& c,
                const std::vector<TelemetryRow>& rows, const report::RgbImage& map) {
  namespace rep = report;
  // Figure 9: the path over the scene map.
  {
    rep::Overlay ov(map, 1);
    ov.text(Point2d{8.0, 8.0}, c.title + ": path (blue), target (red)", rep::colors::kBlack, 0.5);
    ov.save(dir / "trajectory.png");
  }

  std::vector<double> it, t, score, scoreWeak, scoreLost;
  std::vector<double> du, dv, tu, tv, err, fix;
  std::vector<double> tm, rm, rs, tr, ru, rt, trueR, estAtTrue;
  std::vector<double> v, vc, w, wc, pan, tilt;
  for (const TelemetryRow& r : rows) {
    const auto i = static_cast<double>(r.cycle);
    it.push_back(i);
    t.push_back(r.time);
    const bool tracking = r.trackState == "tracking";
    const bool weak = r.trackState == "weak";
    score.push_back(tracking ? r.score : kNaN);
    scoreWeak.push_back(weak ? r.score : kNaN);
    scoreLost.push_back(!tracking && !weak ? r.score : kNaN);
    // Image positions relative to the fixation point, up positive.
    du.push_back(r.trackU - c.desired.x);
    dv.push_back(-(r.trackV - c.desired.y));
    tu.push_back(r.visible ? r.trueU - c.desired.x : kNaN);
    tv.push_back(r.visible ? -(r.trueV - c.desired.y) : kNaN);
    err.push_back(r.trackErrorPx);
    fix.push_back(r.visible ? r.fixationErrorPx : kNaN);
    trueR.push_back(r.trueRange);
    ru.push_back(r.rangeUsed);
    rt.push_back(r.tiltRange);
    if (std::isfinite(r.rangeMeasuredM)) {
      tm.push_back(r.time);
      rm.push_back(r.rangeMeasuredM);
      rs.push_back(std::isfinite(r.rangeSigma) ? r.rangeSigma : kNaN);
      tr.push_back(r.trueRange);
      estAtTrue.push_back(r.rangeMeasuredM);
    }
    v.push_back(r.v);
    vc.push_back(r.vCmd);
    w.push_back(r.w);
    wc.push_back(r.wCmd);
    pan.push_back(r.panDeg);
    tilt.push_back(r.tiltDeg);
  }

  // Figure 8: the correlation peak per iteration.
  {
    rep::Plot p(c.title + ": correlation peak per iteration");
    p.xlabel("iteration (control cycle)").ylabel("normalised score (0.5 unrelated, 1 perfect)");
    p.points("tracking", it, score, small(rep::colors::kBlue));
    p.points("weak", it, scoreWeak, small(rep::colors::kOrange, 3));
    p.points("lost / searching", it, scoreLost, small(rep::colors::kRed, 3));
    p.hline(c.minScore, "minimum score").hline(c.weakScore, "weak below");
    p.yrange(0.4, 1.0);
    p.save(dir / "correlation.png");
  }

  // Figure 7: estimated vs true range.
  {
    rep::Figure fig(1, 2, c.title + ": stereo range");
    rep::Plot& a = fig.at(0, 0);
    a.title("range over time").xlabel("time [s]").ylabel("range [m]");
    a.line("true range", t, trueR, small(rep::colors::kBlack));
    a.line("range used (filtered, predicted)", t, ru, small(rep::colors::kBlue));
    a.errorBars("stereo measurements +- 1 sigma", tm, rm, rs, small(rep::colors::kOrange, 3));
    a.hline(c.stopDistance, "stopping distance");
    rep::Plot& b = fig.at(0, 1);
    b.title("estimated vs true").xlabel("true range [m]").ylabel("estimated range [m]");
    b.points("measurements", tr, estAtTrue, small(rep::colors::kOrange, 3));
    double lo = 0.0, hi = 1.0;
    for (double x : trueR) hi = std::max(hi, x);
    const std::vector<double> diag{lo, hi};
    b.line("estimate = truth", diag, diag, small(rep::colors::kBlack));
    b.vline(c.stopDistance, "stopping distance");
    fig.save(dir / "range.png");
  }

  // Figure 10: where the peak is in the image during the motion.
  {
    rep::Figure fig(1, 2, c.title + ": peak location in the image");
    rep::Plot& a = fig.at(0, 0);
    a.title("offset from the fixation point (px, up positive)").xlabel("x [px]").ylabel("y [px]");
    a.points("tracked peak", du, dv, small(rep::colors::kBlue));
    a.points("designated point (truth)", tu, tv, small(rep::colors::kRed, 2));
    a.hline(0.0).vline(0.0);
    rep::Plot& b = fig.at(0, 1);
    b.title("errors over time").xlabel("time [s]").ylabel("pixels (full resolution)");
    b.line("fixation error (truth vs image centre)", t, fix, small(rep::colors::kRed));
    b.line("tracker error (peak vs truth)", t, err, small(rep::colors::kBlue));
    b.hline(3.0 * c.width / 128.0, "3 px at 128x120");
    fig.save(dir / "image_track.png");
  }

  // Commands and head angles.
  {
    rep::Figure fig(2, 2, c.title + ": commands");
    fig.at(0, 0).title("forward speed").xlabel("time [s]").ylabel("m/s");
    fig.at(0, 0)
        .step("commanded", t, vc, small(rep::colors::kOrange))
        .line("executed", t, v, small(rep::colors::kBlue));
    fig.at(0, 1).title("turn rate").xlabel("time [s]").ylabel("rad/s");
    fig.at(0, 1)
        .step("commanded", t, wc, small(rep::colors::kOrange))
        .line("executed", t, w, small(rep::colors::kBlue));
    fig.at(1, 0)
        .title("pan")
        .xlabel("time [s]")
        .ylabel("deg")
        .line("pan", t, pan, small(rep::colors::kBlue));
    fig.at(1, 1)
        .title("tilt")
        .xlabel("time [s]")
        .ylabel("deg")
        .line("tilt", t, tilt, small(rep::colors::kBlue));
    fig.save(dir / "commands.png", Size{700, 420});
  }
}

}  // namespace vsr::simrover
