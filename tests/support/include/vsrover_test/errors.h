// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The message of the exception a call throws, for tests that check what an error says.
#pragma once

#include <functional>
#include <string>

#include "vsrover/core/error.h"

namespace vsr::test {

/// what() of the \p E that \p f throws; "" when it throws nothing (any other exception escapes,
/// failing the test).
template <class E = Exception>
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace vsr::test
