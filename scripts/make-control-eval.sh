#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Regenerates the closed-loop evaluation in docs/control.md (docs/images/control):
#   - the default ledge_8m run: summary, report and the paper's figures 7-10;
#   - every shipped scenario (data/scenarios) with the default and the paper controller
#     (scenarios/runs.md: the per-scenario table with the paper's field results beside it);
#   - the Monte Carlo batch: 50 generated scenarios, both presets (batch/table.md).
# About 10 minutes on 2 idle cores.
#   scripts/make-control-eval.sh [build-dir] [jobs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
jobs="${2:-2}"
sim="$build/apps/vsr-sim/vsr-sim"
out="$root/docs/images/control"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out/ledge_8m" "$out/scenarios" "$out/batch"

# The README's main job (vsr-demo runs the same scenario): figures of the paper's first run.
"$sim" run "$root/data/scenarios/ledge_8m.yaml" -q -o "$tmp/ledge"
for f in summary.json report.md trajectory.png correlation.png range.png image_track.png \
         commands.png options.yaml; do
  cp "$tmp/ledge/$f" "$out/ledge_8m/$f"
done

# Every shipped scenario, both presets.
"$sim" batch -q -j "$jobs" --presets default,paper --files "$root"/data/scenarios/*.yaml \
  -o "$tmp/scenarios" > /dev/null
for f in runs.md table.md batch.csv batch.png; do cp "$tmp/scenarios/$f" "$out/scenarios/$f"; done

# The Monte Carlo suite.
"$sim" batch -q -j "$jobs" --seeds 50 --presets default,paper -o "$tmp/batch" > /dev/null
for f in table.md runs.md batch.csv batch.png; do cp "$tmp/batch/$f" "$out/batch/$f"; done

echo "closed-loop evaluation in $out (ledge_8m/, scenarios/runs.md, batch/table.md)"
