// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Numbers in messages, reports and text files: one formatter for the whole library.
///
/// formatNumber() gives the shortest text that reads back as the same double ("0.1", "0.09",
/// "1e+308", "-2.5e-07", "nan", "inf"), so an error message names exactly the value it refused,
/// and an absurd value does not print as hundreds of digits. formatFixed() gives a fixed number of
/// decimals, for tables and brief reports meant for people.
///
/// Both use std::to_chars (C++17), not a formatting library: the core layer builds with the C++
/// standard library alone (the embedded core build), and to_chars's shortest round-trip output is
/// the one libfmt gives for "{}".
#pragma once

#include <string>

namespace vsr {

/// The shortest text that reads back as \p v (std::to_chars without a precision).
[[nodiscard]] std::string formatNumber(double v);

/// \p v with \p decimals digits after the point (0 .. 17; more are clamped to 17, negative to 0).
/// Non-finite values read "nan", "inf", "-inf".
[[nodiscard]] std::string formatFixed(double v, int decimals);

}  // namespace vsr
