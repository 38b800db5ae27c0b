// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// How the device servers report what they did with their input (accepted parameter sets,
/// rejected commands, stops) to the program that runs them, which logs it.
#pragma once

#include <functional>
#include <string>

namespace vsr::transport {

enum class EventLevel { kInfo, kWarning };

/// Receives one event: a level and a message that names the topic and the value.
using EventHandler = std::function<void(EventLevel level, const std::string& message)>;

}  // namespace vsr::transport
