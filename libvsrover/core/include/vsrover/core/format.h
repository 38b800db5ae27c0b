// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Numbers in messages, reports and text files: one formatter for the whole library.
///
/// formatNumber() writes a number the way people read one in a message: six significant digits
/// by default, like printf's %.6g ("0.1", "0.09", "1.23457", "1e+308", "-2.5e-07", "nan", "inf"),
/// so an absurd value never prints as hundreds of digits. formatFixed() gives a fixed number of
/// decimals, for tables, brief reports and stamps. Machine-read text (YAML, JSON) is written by
/// its emitters at full precision, not through these.
///
/// Both use std::to_chars (C++17), not a formatting library: the core layer builds with the C++
/// standard library alone (the embedded core build), and to_chars with a precision gives exactly
/// printf's output without its locale.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace vsr {

/// \p v with \p significant digits (1 .. 17, default 6), trailing zeros dropped, exponent form
/// for very large and very small values: printf's %.*g.
[[nodiscard]] std::string formatNumber(double v, int significant = 6);

/// \p v with \p decimals digits after the point (0 .. 17; more are clamped to 17, negative to 0).
/// Non-finite values read "nan", "inf", "-inf".
[[nodiscard]] std::string formatFixed(double v, int decimals);

/// formatFixed(), or \p notFinite for NaN and infinities: a table cell or a report line for a
/// measure a run does not have ("n/a", "-").
[[nodiscard]] std::string formatFixedOr(double v, int decimals, std::string_view notFinite);

/// Text from outside (a value read from a file or a message) as it may appear in a message: at
/// most \p maxBytes bytes of it (default 60; cut before a character, never inside one) followed
/// by "... (N bytes)" when it is longer, control characters and bytes that are not UTF-8 written
/// as \xNN. A megabyte string or binary bytes then cost a message one short line.
[[nodiscard]] std::string formatExcerpt(std::string_view text, std::size_t maxBytes = 60);

/// \p text as a finite number when all of it is one, none otherwise: the one reading of a number
/// in text from outside (a flag, a CSV cell, a query parameter). std::from_chars, so no leading
/// "+", no spaces, no "nan" or "inf", no value beyond a double's range; the caller names the
/// field in its refusal.
[[nodiscard]] std::optional<double> parseFiniteNumber(std::string_view text);

}  // namespace vsr
