#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The whole test suite: set up what is missing, build, run every test; then, built with
# AddressSanitizer + UndefinedBehaviorSanitizer, the tests labelled "sanitize": every unit test
# in libvsrover/ (where every parser, reader, message check and server lives) and the device
# processes under hostile and faulty input. The other programs and the whole-traverse suites run
# in the first pass only, which keeps a cold run on two cores under 30 minutes (docs/running.md,
# "Build time").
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
  "$root/scripts/setup.sh" --sanitize --target vsr_sanitize_tests
  echo "[test] ASan+UBSan build: the library's unit tests and the device processes' (label sanitize)" >&2
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build-asan" -j "$jobs" --output-on-failure --timeout 1800 -L sanitize
fi
echo "[test] all passed" >&2
