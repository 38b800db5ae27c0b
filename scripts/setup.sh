#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Sets up what is missing on a Debian 12 machine and builds vsrover. Idempotent: a second run
# installs nothing and rebuilds only what changed.
#
#   scripts/setup.sh [--build-dir DIR] [--sanitize] [--target T] [--no-build]
#
#   --build-dir DIR  build tree (default: build, or build-asan with --sanitize)
#   --sanitize       configure with AddressSanitizer + UndefinedBehaviorSanitizer
#   --target T       build only target T (default: everything)
#   --no-build       install packages and test data only
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir=""
sanitize=OFF
do_build=1
target=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --sanitize) sanitize=ON; shift ;;
    --target) target=(--target "$2"); shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h|--help) sed -n '3,12p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
if [ -z "$build_dir" ]; then
  if [ "$sanitize" = ON ]; then build_dir="$root/build-asan"; else build_dir="$root/build"; fi
fi

# Build and run-time dependencies (Debian 12 packages only).
packages=(
  build-essential cmake ninja-build pkg-config git file ccache
  libvisp-dev libopencv-dev libopencv-contrib-dev libeigen3-dev libceres-dev
  cyclonedds-dev cyclonedds-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libcpp-httplib-dev
  clang-format clang-tidy
  visp-images-data
  chromium chromium-driver nodejs
  g++-aarch64-linux-gnu qemu-user-static
)
# Data packages whose images the tests read; only their files are needed, so they are
# downloaded and unpacked into the cache instead of installed (python3-skimage alone would pull
# ~140 Python packages).
data_packages=(python3-skimage opencv-doc)
data_dir="${VSR_DEBIAN_DATA_DIR:-$root/.cache/debian-data}"

log() { echo "[setup] $*" >&2; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo "$@"
  else log "need root to run: $*"; exit 1
  fi
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${#missing[@]} missing packages: ${missing[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
else
  log "all ${#packages[@]} packages present"
fi

mkdir -p "$data_dir/debs"
for p in "${data_packages[@]}"; do
  stamp="$data_dir/.$p.unpacked"
  if [ -f "$stamp" ]; then continue; fi
  log "fetching data package $p into $data_dir"
  if ! ls "$data_dir/debs/${p}"_*.deb >/dev/null 2>&1; then
    (cd "$data_dir/debs" && apt-get download "$p" 2>/dev/null) || {
      as_root apt-get update -qq
      (cd "$data_dir/debs" && apt-get download "$p")
    }
  fi
  for deb in "$data_dir/debs/${p}"_*.deb; do dpkg-deb -x "$deb" "$data_dir"; done
  touch "$stamp"
done
for f in usr/lib/python3/dist-packages/skimage/data/gravel.png \
         usr/share/doc/opencv-doc/examples/data/aloeL.jpg; do
  [ -f "$data_dir/$f" ] || { log "data file $data_dir/$f missing after unpacking"; exit 1; }
done
log "test imagery in $data_dir"

if [ "$do_build" -eq 1 ]; then
  log "build tree $build_dir (sanitizers: $sanitize)"
  # Line tables only (-g1): backtraces and profiles keep file and line, and a heavy file compiles
  # in ~70 % of the -O2 -g time (a plain cmake configure keeps CMake's -O2 -g). The sanitizer
  # build is for finding bugs, not for speed: -O1 (the level ASan documents) and no benchmarks.
  opt=-O2
  extra=()
  if [ "$sanitize" = ON ]; then
    opt=-O1
    extra=(-DVSR_BUILD_BENCHMARKS=OFF)
  fi
  extra+=("-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$opt -g1 -DNDEBUG"
          "-DCMAKE_C_FLAGS_RELWITHDEBINFO=$opt -g1 -DNDEBUG")
  args=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVSR_SANITIZE="$sanitize"
        -DVSR_DEBIAN_DATA_DIR="$data_dir" "${extra[@]}")
  # Configure only a new tree or one configured with other arguments: the build re-runs CMake by
  # itself when a CMakeLists.txt changes, and a needless configure costs time on every run.
  stamp="$build_dir/.vsr-setup-args"
  if [ ! -f "$build_dir/build.ninja" ] || [ "$(cat "$stamp" 2>/dev/null)" != "${args[*]}" ]; then
    log "configuring $build_dir"
    cmake -S "$root" -B "$build_dir" "${args[@]}" >/dev/null
    printf '%s' "${args[*]}" >"$stamp"
  fi
  log "building (this takes a few minutes the first time)"
  cmake --build "$build_dir" "${target[@]}"
fi
