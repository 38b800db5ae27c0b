// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Progress of long work on stderr.
///
/// \code
///   vsr::report::Progress progress("simulating", frames);
///   for (std::uint64_t i = 0; i < frames; ++i) {
///     step();
///     progress.update(i + 1);    // cheap: call it every iteration
///   }
///   progress.finish();           // "simulating: done 600 in 12.3 s (48.8/s)"
/// \endcode
///
/// On a terminal the line is redrawn in place at most ~10 times per second with a bar,
/// percentage, rate and ETA. When stderr is not a terminal (CI logs, pipes) it prints a plain
/// line each time another 10% is done (or every 10 s for a counter without a total), so logs
/// stay short.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>

namespace vsr::report {

/// How a Progress reports.
struct ProgressOptions {
  /// Terminal or log output.
  enum class Mode {
    kAuto,   ///< kTty when writing to std::cerr and stderr is a terminal, else kPlain.
    kTty,    ///< Redraw one line in place ("\r").
    kPlain,  ///< Occasional whole lines.
  };
  bool quiet = false;  ///< Print nothing at all.
  Mode mode = Mode::kAuto;
  std::ostream* out = nullptr;  ///< Stream to write to; nullptr (default): std::cerr.
  double redrawSeconds = 0.1;   ///< kTty: least time between redraws (0.001 .. 60 s).
  int plainPercentStep = 10;    ///< kPlain with a total: a line every this many percent (1 .. 50).
  double plainSeconds = 10.0;   ///< kPlain without a total: a line every this many seconds (> 0).
  int barWidth = 30;            ///< kTty: characters in the bar (0 .. 200; 0 = no bar).
  /// Clock to use (for tests); empty (default): std::chrono::steady_clock::now.
  std::function<std::chrono::steady_clock::time_point()> clock;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// A progress bar or counter. Not thread-safe: update it from one thread.
///
/// update() is an inline compare in the common case; it reads the clock only every so many calls
/// (the stride adapts so the clock is read at most a few hundred times per second), and in plain
/// mode with a total only when the next line is due. Because of the stride, after a sudden
/// slow-down of the work by a factor F the next redraw may come up to about F x 5 ms late; the
/// stride then re-adapts at once.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  /// \p total: amount of work (0: unknown, shown as a counter). Nothing is printed until the
  /// first update() or finish().
  /// \throws vsr::InvalidArgument for invalid options.
  Progress(std::string label, std::uint64_t total, ProgressOptions options = {});
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Calls finish() if it was not called.
  ~Progress();

  /// Reports that \p done units of work are complete.
  void update(std::uint64_t done) {
    done_ = done;
    if (done_ >= nextCheck_) check();
  }
  /// Reports \p n more units.
  void add(std::uint64_t n = 1) { update(done_ + n); }
  /// Prints the final line (total work, time, rate) and ends the terminal line. Idempotent.
  void finish();

  [[nodiscard]] std::uint64_t done() const { return done_; }
  [[nodiscard]] std::uint64_t total() const { return total_; }
  /// The mode in use (kTty or kPlain, never kAuto).
  [[nodiscard]] ProgressOptions::Mode mode() const { return mode_; }
  /// How many times the clock was read (to check that update() stays cheap).
  [[nodiscard]] std::uint64_t clockReads() const { return clockReads_; }

 private:
  static constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

  void check();
  Clock::time_point now();
  void drawTty(Clock::time_point t, bool final);
  void printPlain(Clock::time_point t);
  [[nodiscard]] std::uint64_t threshold(int bucket) const;
  [[nodiscard]] std::string status(Clock::time_point t) const;

  std::string label_;
  std::uint64_t total_;
  ProgressOptions options_;
  std::ostream* out_;
  ProgressOptions::Mode mode_;
  std::uint64_t done_ = 0;
  std::uint64_t nextCheck_ = 0;
  std::uint64_t stride_ = 1;
  std::uint64_t clockReads_ = 0;
  int bucket_ = 0;  // kPlain with a total: last percent bucket printed
  bool started_ = false;
  bool finished_ = false;
  std::size_t lastWidth_ = 0;
  Clock::time_point start_{};
  Clock::time_point lastCheck_{};
  Clock::time_point lastDraw_{};
};

}  // namespace vsr::report
