#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The paper's Table 1 run: the long traverse with a 6-minute delay each way, operated by one
# uploaded command sequence (approach the outcrop, panorama, report), in lockstep simulated time.
# Writes OUT/table.csv (time, X, Y, heading, distance), OUT/run.json, OUT/trajectory.png.
#
#   scripts/make-table1.sh [BUILD_DIR] [OUT] [DELAY_S]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/out/table1}"
delay="${3:-360}"
ninja -C "$build" vsr-operator
domain=$(( (RANDOM % 200) + 20 ))
"$build/apps/vsr-operator/vsr-operator" --launch "$root/data/scenarios/table1_delayed.yaml" \
  --launch-out "$out/rover" --delay "$delay" --script sequence --out "$out" \
  --domain "$domain" --namespace "table1_$$"
