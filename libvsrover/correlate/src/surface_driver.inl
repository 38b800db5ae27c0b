// SPDX-License-Identifier: GPL-2.0-or-later
// Private: the correlation driver, included by each kernel build (lanes_*.cpp) after it has
// defined its inner loop
//
//   void accumulateLanes(const std::uint64_t* lanes, int n, std::ptrdiff_t stride,
//                        const std::uint64_t* templ, int count, std::int32_t* acc);
//   // acc[i] += sum_{k < count} popcount(lanes[i + stride * k] ^ templ[k]),  i in [0, n)
//
// so that the whole driver, not only the inner loop, is compiled for that instruction set (the
// window extraction below vectorises with AVX2's variable shifts). Internal linkage keeps the
// copies apart: with external linkage the linker would keep just one of them.
//
// Layout: for a strip of up to kStripWidth consecutive x positions, lanes[r][i] holds the
// template-width window of image row y0 + r starting at column x0 + xs + i (one 64-bit chunk of
// the template width at a time). Positions along a row of the surface are then contiguous in
// memory, and template row k of the position at (i, y) reads lanes[y + k][i]: the inner loop runs
// over i with a stride of one lane row per template row. For widths <= 32, paired[r][i] packs
// lanes[r][i] and lanes[r + 1][i] in one word, so one popcount scores two template rows.
#include <algorithm>
#include <cstdint>

namespace {  // NOLINT(cert-dcl59-cpp, google-build-namespaces): one copy per including file

// Windows of `bits` bits of `row` starting at bit offsets offset + i, i in [0, n).
inline void extractWindows(const std::uint64_t* row, int offset, int n, std::uint64_t mask,
                           std::uint64_t* out) {
  const std::uint64_t* w = row + (offset >> 6);
  const int s0 = offset & 63;
  // Offsets s0 + i below 64 take bits from words w[0], w[1]; the rest from w[1], w[2].
  const int firstPart = std::min(n, 64 - s0);
  const std::uint64_t a = w[0];
  const std::uint64_t b = w[1];
  for (int i = 0; i < firstPart; ++i) {
    const int s = s0 + i;
    // (b << 1) << (63 - s) == b << (64 - s), without the undefined shift by 64 at s == 0.
    out[i] = ((a >> s) | ((b << 1) << (63 - s))) & mask;
  }
  if (firstPart < n) {
    const std::uint64_t c = w[2];
    for (int i = firstPart; i < n; ++i) {
      const int s = s0 + i - 64;
      out[i] = ((b >> s) | ((c << 1) << (63 - s))) & mask;
    }
  }
}

inline void scoreSurfaceWith(const vsr::SurfaceJob& job, const vsr::detail::SurfaceBuffers& buf) {
  const int tw = job.templ.width;
  const int th = job.templ.height;
  const int rows = job.ny + th - 1;  // image rows under one column of positions
  const int chunks = (tw + 63) / 64;
  std::int32_t* mism = job.scores;  // accumulates mismatches, converted to scores at the end
  std::fill(mism, mism + static_cast<std::ptrdiff_t>(job.nx) * job.ny, 0);

  for (int xs = 0; xs < job.nx; xs += vsr::detail::kStripWidth) {
    const int n = std::min(vsr::detail::kStripWidth, job.nx - xs);
    const std::ptrdiff_t ls = n;  // lane row stride
    for (int c = 0; c < chunks; ++c) {
      const int bits = std::min(64, tw - 64 * c);
      const std::uint64_t mask = bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
      const int offset = job.x0 + xs + 64 * c;
      for (int r = 0; r < rows; ++r) {
        extractWindows(job.image.words + (job.y0 + r) * job.image.wordsPerRow, offset, n, mask,
                       buf.lanes + r * ls);
      }
      const std::uint64_t* trow = job.templ.words + c;
      const std::ptrdiff_t tstride = job.templ.wordsPerRow;
      if (bits <= 32) {
        for (int r = 0; r + 1 < rows; ++r) {
          const std::uint64_t* lo = buf.lanes + r * ls;
          const std::uint64_t* hi = lo + ls;
          std::uint64_t* p = buf.paired + r * ls;
          for (int i = 0; i < n; ++i) p[i] = lo[i] | (hi[i] << 32);
        }
        const int pairs = th / 2;
        for (int k = 0; k < pairs; ++k) {
          buf.templ[k] = trow[2 * k * tstride] | (trow[(2 * k + 1) * tstride] << 32);
        }
        for (int y = 0; y < job.ny; ++y) {
          accumulateLanes(buf.paired + y * ls, n, 2 * ls, buf.templ, pairs,
                          mism + static_cast<std::ptrdiff_t>(y) * job.nx + xs);
        }
        if (th % 2 != 0) {  // the last template row on its own
          buf.templ[0] = trow[(th - 1) * tstride];
          for (int y = 0; y < job.ny; ++y) {
            accumulateLanes(buf.lanes + (y + th - 1) * ls, n, ls, buf.templ, 1,
                            mism + static_cast<std::ptrdiff_t>(y) * job.nx + xs);
          }
        }
      } else {
        for (int k = 0; k < th; ++k) buf.templ[k] = trow[k * tstride];
        for (int y = 0; y < job.ny; ++y) {
          accumulateLanes(buf.lanes + y * ls, n, ls, buf.templ, th,
                          mism + static_cast<std::ptrdiff_t>(y) * job.nx + xs);
        }
      }
    }
  }
  const std::int32_t total = tw * th;
  for (std::ptrdiff_t i = 0, e = static_cast<std::ptrdiff_t>(job.nx) * job.ny; i < e; ++i) {
    mism[i] = total - mism[i];
  }
}

}  // namespace
