// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Typed exceptions thrown by libvsrover.
///
/// Every error that comes from user input (a file, a size, a parameter) is reported with one of
/// these types and a message that names the offending value, so a caller can catch by category
/// and show the message as is. Real-time paths (tracking, control) report through status values
/// instead and throw only on programming errors or invalid configuration.
#pragma once

#include <stdexcept>
#include <string>

namespace vsr {

/// Base of every exception libvsrover throws.
class Exception : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parameter or argument is out of its documented range (the message names it and the range).
class InvalidArgument : public Exception {
 public:
  using Exception::Exception;
};

/// Two sizes do not fit together: template larger than image, window off the image, mismatched
/// image sizes. The message names both sizes.
class SizeError : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

/// A file could not be read or written (the message names the path and the reason).
class IoError : public Exception {
 public:
  using Exception::Exception;
};

/// A configuration file or document is malformed, or a field is missing or has the wrong type.
class ConfigError : public Exception {
 public:
  using Exception::Exception;
};

}  // namespace vsr
