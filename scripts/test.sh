#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The whole test suite: set up what is missing, build, run every test; then the same with
# AddressSanitizer + UndefinedBehaviorSanitizer (tests labelled "slow" or "scenario", whole
# simulated traverses, run in the first pass only).
#
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sanitize=1
[ "${1:-}" = "--no-sanitize" ] && sanitize=0
jobs="$(nproc)"

"$root/scripts/setup.sh"
echo "[test] release build: all tests" >&2
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure --timeout 900

echo "[test] ARM64 cross build of the core layers, run under qemu-user" >&2
"$root/scripts/check-cross.sh" "$root/build-arm64"

if [ "$sanitize" -eq 1 ]; then
  "$root/scripts/setup.sh" --sanitize
  echo "[test] ASan+UBSan build: all tests except those labelled slow or scenario" >&2
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build-asan" -j "$jobs" --output-on-failure --timeout 1800 -LE "slow|scenario"
fi
echo "[test] all passed" >&2
