#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Screenshots of the operator console for docs/operator.md (docs/images/operator/*.png), taken
# by the browser test's own WebDriver session (tests/operator/console_test.mjs) in headless
# Chromium: idle, designated, approaching, arrived; then the delayed run (--delay 20).
#
#   scripts/make-operator-screenshots.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="$root/docs/images/operator"
ninja -C "$build" vsr-operator
node "$root/tests/operator/console_test.mjs" --operator "$build/apps/vsr-operator/vsr-operator" \
  --scenario "$root/data/scenarios/operator_short.yaml" --screenshots "$out"
echo "screenshots in $out"
