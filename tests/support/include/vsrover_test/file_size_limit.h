// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A write that fails midway, whoever runs the test (root ignores file permissions): while a
/// FileSizeLimit lives, files of this process may not grow past a size (RLIMIT_FSIZE); a write
/// beyond it fails with EFBIG instead of raising SIGXFSZ, which is ignored meanwhile.
#pragma once

#include <csignal>
#include <sys/resource.h>

namespace vsr::test {

/// Lowers RLIMIT_FSIZE to \p bytes for its lifetime and ignores SIGXFSZ; restores both after.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  void (*handler_)(int) = nullptr;
};

}  // namespace vsr::test
