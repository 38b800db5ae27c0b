#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Regenerates the tracker evaluation in docs/tracker.md: table, JSON, figure and the overlay
# example (about 10 minutes on one core; CSRT dominates).
#   scripts/make-tracker-eval.sh [build-dir]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
out="$root/docs/images/tracker"
mkdir -p "$out"
"$build/apps/vsr-track-eval/vsr-track-eval" --per-set 30 --frames 60 --seed 1 \
  --json-out "$out/eval.json" --table "$out/eval_table.md" --plot "$out/eval.png"
# Ablations: the default tracker with one improvement taken out at a time (data/track/*.yaml).
ids="sign-default"
for a in no_anchor full_anchor_correction paper_refresh no_roll no_scale no_foveal foveal_full_res; do
  ids="$ids,sign-yaml:data/track/ablation_$a.yaml"
done
(cd "$root" && "$build/apps/vsr-track-eval/vsr-track-eval" --per-set 30 --frames 60 --seed 1 \
  --trackers "$ids" --table "$out/ablation_table.md" --json-out "$out/ablation.json" >/dev/null)
# Overlay example on a real sequence (visp-images-data "cube"): first and last frames.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
images="${VSR_VISP_IMAGES_DIR:-/usr/share/visp-images-data/ViSP-images}"
# Run in the temporary folder with relative outputs, so the JSON names no folder of this machine.
(cd "$tmp" && "$build/apps/vsr-track/vsr-track" --init 192,144 "$images/cube/image.*.pgm" \
  --out cube_track.csv --overlay ov --json) > "$out/cube_track.json"
cp "$tmp/cube_track.csv" "$out/cube_track.csv"
for f in 00000 00079; do cp "$tmp/ov/frame_$f.png" "$out/cube_$f.png"; done
"$build/apps/vsr-bench/vsr-bench" tracker > "$out/bench_tracker.txt" 2>&1 || true
echo "tracker evaluation in $out (table: eval_table.md)"
