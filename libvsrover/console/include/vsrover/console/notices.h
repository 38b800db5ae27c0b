// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The operator's notices: what the console answered to a command from the page, then what
/// became of it (it reached the rover, the rover accepted or refused it). The page has two
/// boxes for them: commands (designations, drive, stop, emergency stop, look around,
/// sequences) and parameter sets.
///
/// Every notice has an id, larger for every newer command, and a sequence number, larger for
/// every change to any notice. A page that polls shows the newest notice of each box (the
/// highest id) and replaces what it shows only with a higher id, or the same id at a higher
/// sequence number: a refusal stays until the operator acts again, even when the answer to an
/// older command comes down later.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include <nlohmann/json.hpp>

namespace vsr::console {

/// Where the page shows a notice.
enum class NoticeBox : std::uint8_t {
  kCommand,     ///< "command": designations, drive, stop, emergency stop, look around, sequences.
  kParameters,  ///< "parameters": parameter sets.
};

/// What became of a command so far.
enum class NoticeOutcome : std::uint8_t {
  kPending,   ///< "pending": on the uplink, or on the rover with no answer yet.
  kAccepted,  ///< "accepted": the rover took it.
  kRefused,   ///< "refused": the console or the rover refused it (the message says who and why).
};

/// "command" or "parameters".
[[nodiscard]] const char* toString(NoticeBox box);
/// "pending", "accepted" or "refused".
[[nodiscard]] const char* toString(NoticeOutcome outcome);

/// One notice (see the file comment).
struct Notice {
  std::uint64_t id = 0;                             ///< Larger for every newer command (0: none).
  std::uint64_t seq = 0;                            ///< Larger for every change to any notice.
  NoticeBox box = NoticeBox::kCommand;              ///< Where the page shows it.
  NoticeOutcome outcome = NoticeOutcome::kPending;  ///< What became of the command so far.
  std::string message;                              ///< What the operator reads.
  double time = 0.0;                                ///< Console time of the latest change (s).
  /// {"id", "seq", "box", "outcome", "message", "time"} (time null when not finite).
  [[nodiscard]] nlohmann::json toJson() const;
};

/// The notices of the latest commands. Not thread-safe: the console locks around it.
class NoticeBoard {
 public:
  /// How many notices are kept (the oldest are dropped; updates to them are ignored).
  static constexpr std::size_t kKept = 64;

  /// A new notice at console time \p now: the newest of its box.
  const Notice& post(double now, NoticeBox box, NoticeOutcome outcome, std::string message);
  /// Changes notice \p id (a new sequence number); false when it is no longer kept.
  bool update(std::uint64_t id, double now, NoticeOutcome outcome, std::string message);
  /// Notice \p id, or nullptr when it is not kept.
  [[nodiscard]] const Notice* find(std::uint64_t id) const;
  /// The newest notice of \p box (the highest id), or nullptr before one.
  [[nodiscard]] const Notice* newest(NoticeBox box) const;
  /// {"command": newest or null, "parameters": newest or null}: GET /api/state's notices.
  [[nodiscard]] nlohmann::json toJson() const;

 private:
  std::deque<Notice> notices_;  // oldest first
  std::uint64_t nextId_ = 1;
  std::uint64_t seq_ = 0;
};

}  // namespace vsr::console
