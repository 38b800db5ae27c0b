#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The operator console on the simulated rover: sets up what is missing (scripts/setup.sh), then
# starts the rover's processes on loopback and the console, and prints the console's URL
# (http://127.0.0.1:PORT/, open it in a browser on this machine). Ctrl-C ends everything.
#
#   scripts/operator.sh [SCENARIO.yaml] [vsr-operator options, e.g. --delay 360 --port 8080]
#
# Default scenario: data/scenarios/ledge_8m.yaml (the paper's 8.5 m approach). docs/operator.md.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VSR_BUILD_DIR:-$root/build}"
scenario="$root/data/scenarios/ledge_8m.yaml"
if [ $# -gt 0 ] && [[ "$1" != -* ]]; then scenario="$1"; shift; fi
"$root/scripts/setup.sh" --build-dir "$build"
mkdir -p "$root/out"
exec "$build/apps/vsr-operator/vsr-operator" --launch "$scenario" \
  --launch-out "$root/out/operator" "$@"
