#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# clang-format check and clang-tidy over the project's own sources (uses build/compile_commands.json).
#   scripts/lint.sh [--fix-format] [files...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
fix=0
if [ "${1:-}" = "--fix-format" ]; then fix=1; shift; fi
if [ $# -gt 0 ]; then files=("$@"); else
  mapfile -t files < <(git ls-files 'libvsrover/*.cpp' 'libvsrover/*.h' 'apps/*.cpp' 'apps/*.h' 'calib/*.cpp' 'calib/*.h' 'tests/*.cpp' 'tests/*.h')
fi
if [ "$fix" -eq 1 ]; then clang-format -i "${files[@]}"; exit 0; fi
# grep -c exits 1 when it counts nothing: a clean tree must not end the script before clang-tidy.
differ="$(clang-format --dry-run "${files[@]}" 2>&1 | grep -c "warning:" || true)"
echo "[lint] clang-format: $differ lines differ (scripts/lint.sh --fix-format to apply)"
[ -f build/compile_commands.json ] || { echo "[lint] configure first: scripts/setup.sh" >&2; exit 1; }
cpp=()
for f in "${files[@]}"; do [[ "$f" == *.cpp ]] && cpp+=("$f"); done
clang-tidy -p build --quiet "${cpp[@]}"
