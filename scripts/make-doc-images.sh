#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Regenerates the pictures and tables in docs/ that the project's own tools make.
#   scripts/make-doc-images.sh [build-dir]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
img="$root/docs/images/correlator"
mkdir -p "$img"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$build/apps/vsr-correlator-demo/vsr-correlator-demo" --out "$tmp/demo" >/dev/null
cp "$tmp/demo/sign_image.png" "$tmp/demo/surface.png" "$tmp/demo/track.png" "$img/"
cp "$tmp/demo/frame.png" "$img/"
(cd "$build/libvsrover/correlate" && rm -f correlator_accuracy.md && ./correlate_accuracy_test >/dev/null \
  && cp correlator_accuracy.md "$root/docs/correlator_accuracy.md")
echo "docs images in $img; accuracy tables in docs/correlator_accuracy.md"
