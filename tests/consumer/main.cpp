// SPDX-License-Identifier: GPL-2.0-or-later
// Downstream use of an installed libvsrover: make a sign image, cut a template, find it again.
#include <cstdio>
#include <random>
#include <vsrover/correlate/correlator.h>
#include <vsrover/signal/sign_front_end.h>

int main() {
  vsr::GrayImage img(640, 480);
  std::mt19937 rng(5);
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) img(x, y) = static_cast<std::uint8_t>(rng() & 255U);
  }
  vsr::SignFrontEnd frontEnd;
  const vsr::SignImage signs = frontEnd.process(vsr::view(img));
  const vsr::SignTemplate templ = vsr::SignTemplate::cut(signs, 70, 50);
  vsr::Correlator correlator;
  const vsr::Match m = correlator.search(templ, signs);
  std::printf("found %d,%d score %d/%d kernel %s\n", m.best.x, m.best.y, m.best.score, m.maxScore,
              std::string(vsr::kernelName(correlator.kernel())).c_str());
  return (m.best.x == 70 && m.best.y == 50 && m.best.score == m.maxScore) ? 0 : 1;
}
