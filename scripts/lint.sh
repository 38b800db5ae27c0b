#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# clang-format check and clang-tidy over the project's own sources (the commands of
# build/compile_commands.json, without precompiled headers).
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
# clang-tidy gets the build's commands without its precompiled headers (GCC's .gch files are
# not clang's; each file is read with its own includes, so a missing #include shows), and one
# command per source file where the build compiles unity batches (a batch's command serves each
# file it includes).
mkdir -p build/lint
python3 - build/compile_commands.json build/lint/compile_commands.json <<'PY'
import json, re, sys
out = []
for c in json.load(open(sys.argv[1])):
    c["command"] = re.sub(r" -Winvalid-pch| -include \S*cmake_pch\.hxx", "", c["command"])
    if re.search(r"/Unity/unity_\d+_cxx\.cxx$", c["file"]):
        for source in re.findall(r'^#include "([^"]+)"', open(c["file"]).read(), re.M):
            out.append(dict(c, file=source, command=c["command"].replace(c["file"], source)))
    else:
        out.append(c)
json.dump(out, open(sys.argv[2], "w"), indent=0)
PY
clang-tidy -p build/lint --quiet "${cpp[@]}"
