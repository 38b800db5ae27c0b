// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_app/cli.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>
#include <vector>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::app {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == sep) {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

template <class T>
bool parseNumber(const std::string& s, T& out) {
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end && !s.empty();
}

}  // namespace

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return std::nullopt;
}

CLI::Validator finiteWithin(double lo, double hi) {
  const std::string range = formatNumber(lo) + " .. " + formatNumber(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::optional<double> v = parseFiniteNumber(text);
        if (v && *v >= lo && *v <= hi) return {};
        return "'" + formatExcerpt(text) + "' is not a number within " + range;
      },
      "NUMBER in " + range);
}

Rect parseRect(const std::string& text) {
  const auto p = split(text, ',');
  Rect r;
  if (p.size() != 4 || !parseNumber(p[0], r.x) || !parseNumber(p[1], r.y) ||
      !parseNumber(p[2], r.width) || !parseNumber(p[3], r.height) || r.width <= 0 ||
      r.height <= 0) {
    throw InvalidArgument("rectangle '" + text + "' is not of the form x,y,w,h with w, h > 0");
  }
  return r;
}

Point2d parsePoint(const std::string& text) {
  const auto p = split(text, ',');
  Point2d pt;
  if (p.size() != 2 || !parseNumber(p[0], pt.x) || !parseNumber(p[1], pt.y) ||
      !std::isfinite(pt.x) || !std::isfinite(pt.y)) {
    throw InvalidArgument("point '" + text + "' is not of the form X,Y");
  }
  return pt;
}

int runMain(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitError;
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder that cannot be made or a file that cannot be moved: the user's disk or
    // permissions, not a bug. Its text names the operation and the paths.
    std::cerr << program << ": " << e.what() << "\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace vsr::app
