#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Cross-compiles the dependency-free layers (core, signal, correlate) for 64-bit ARM and runs
# their self-check under qemu-user: the portable scalar kernel must build and agree off x86.
#   scripts/check-cross.sh [build-dir]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-arm64}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/aarch64-linux-gnu.cmake" \
  -DVSR_CORE_ONLY=ON -DVSR_BUILD_TESTS=OFF -DBUILD_SHARED_LIBS=OFF \
  -DCMAKE_EXE_LINKER_FLAGS=-static >/dev/null
cmake --build "$build" --target vsr-core-smoke
file "$build/tests/core_smoke/vsr-core-smoke" | grep -q "ARM aarch64" \
  || { echo "[cross] not an AArch64 binary" >&2; exit 1; }
qemu-aarch64-static "$build/tests/core_smoke/vsr-core-smoke"
