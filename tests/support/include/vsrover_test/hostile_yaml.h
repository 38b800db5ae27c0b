// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Parameter sets and configuration texts a process must refuse without falling over: YAML that
/// is valid but fits no options struct, YAML that is not valid, and text that is not YAML at all.
/// Shared by the parameter-server unit test and the multi-process device tests.
#pragma once

#include <string>
#include <vector>

namespace vsr::test {

/// One hostile text and what it is (for failure messages).
struct HostileText {
  std::string name;
  std::string text;
};

/// The hostile texts: a key that is not a name (a list, a map, an empty key), a list where the
/// map belongs, nesting deeper than yaml-cpp's depth guard, a 1 MB string, binary bytes, an alias
/// without anchor, a `!!binary` value, an unclosed flow.
inline std::vector<HostileText> hostileParameterTexts() {
  std::string binary;
  for (int b = 1; b < 256; ++b) binary += static_cast<char>(b);  // no NUL: DDS strings end there
  return {
      {"list key", "{[a, b]: 1}"},
      {"map key", "? {max_speed: 1}\n: 2\n"},
      {"empty key", "{~: 1}"},
      {"list at the root", "[max_speed, 0.05]"},
      {"deep nesting", std::string(100000, '[')},
      {"deep valid nesting", std::string(500, '[') + std::string(500, ']')},
      {"1 MB string", "max_speed: " + std::string(1 << 20, '9')},
      {"1 MB key", std::string(1 << 20, 'k') + ": 1"},
      {"binary bytes", binary},
      {"alias without anchor", "max_speed: *nowhere"},
      {"binary tag", "max_speed: !!binary AAECAwQ="},
      {"unclosed flow", "{max_speed: [0.05"},
  };
}

}  // namespace vsr::test
