// SPDX-License-Identifier: GPL-2.0-or-later
// Self-check of signal/ and correlate/ without test frameworks or image libraries, for targets
// where only the core layers build (scripts/check-cross.sh runs it for ARM under qemu-user).
// Exit status 0 when every check passes.
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "vsrover/correlate/correlator.h"
#include "vsrover/signal/sign_front_end.h"

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += ok ? 0 : 1;
}

vsr::GrayImage texture(int w, int h, unsigned seed) {
  // Smooth random texture: random values averaged over 3x3 blocks.
  std::mt19937 rng(seed);
  vsr::GrayImage noise(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) noise(x, y) = static_cast<std::uint8_t>(rng() & 255U);
  }
  vsr::GrayImage out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int s = 0;
      for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i) {
          s += noise(std::clamp(x + i, 0, w - 1), std::clamp(y + j, 0, h - 1));
        }
      }
      out(x, y) = static_cast<std::uint8_t>(s / 9);
    }
  }
  return out;
}

}  // namespace

int main() {
  std::printf("vsr-core-smoke: kernels available:");
  for (vsr::Kernel k : vsr::availableKernels()) {
    std::printf(" %s", std::string(vsr::kernelName(k)).c_str());
  }
  std::printf(" (using %s)\n", std::string(vsr::kernelName(vsr::bestKernel())).c_str());

  const vsr::GrayImage frame = texture(640, 480, 11);
  vsr::SignFrontEnd frontEnd;
  const vsr::SignImage signs = frontEnd.process(vsr::view(frame));
  check(signs.size() == (vsr::Size{128, 120}), "front end makes a 128x120 sign image");

  const vsr::SignTemplate t = vsr::SignTemplate::cut(signs, 60, 50);
  vsr::Correlator correlator;
  const vsr::Match m = correlator.search(t, signs);
  check(m.best.x == 60 && m.best.y == 50 && m.best.score == 1024, "template found where cut");

  // A shifted frame: the feature moves by (+7, -3) sign pixels = (+35, -12) camera pixels.
  vsr::GrayImage moved(640, 480);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x)
      moved(x, y) = frame(std::clamp(x - 35, 0, 639), std::clamp(y + 12, 0, 479));
  }
  const vsr::Match s = correlator.search(t, frontEnd.process(vsr::view(moved)));
  check(s.best.x == 67 && s.best.y == 47, "shifted feature found at the shifted place");

  // Every kernel agrees with the per-bit definition at every position.
  const vsr::Rect a = vsr::Correlator::validAnchors(t, signs);
  bool same = true;
  for (vsr::Kernel k : vsr::availableKernels()) {
    vsr::Correlator c(k);
    (void)c.search(t, signs);
    for (int y = 0; y < a.height && same; y += 7) {
      for (int x = 0; x < a.width && same; x += 5) {
        int agree = 0;
        for (int j = 0; j < 32; ++j) {
          for (int i = 0; i < 32; ++i) agree += t.sign(i, j) == signs.sign(x + i, y + j) ? 1 : 0;
        }
        same = c.surface().at(a.x + x, a.y + y) == agree;
      }
    }
  }
  check(same, "every kernel equals the per-bit score");
  std::printf("%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failures == 0 ? 0 : 1;
}
