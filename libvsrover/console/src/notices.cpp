// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/console/notices.h"

#include <utility>

#include "json_number.h"

namespace vsr::console {

const char* toString(NoticeBox box) {
  return box == NoticeBox::kParameters ? "parameters" : "command";
}

const char* toString(NoticeOutcome outcome) {
  switch (outcome) {
    case NoticeOutcome::kAccepted: return "accepted";
    case NoticeOutcome::kRefused: return "refused";
    case NoticeOutcome::kPending: break;
  }
  return "pending";
}

nlohmann::json Notice::toJson() const {
  return {{"id", id},
          {"seq", seq},
          {"box", toString(box)},
          {"outcome", toString(outcome)},
          {"message", message},
          {"time", detail::num(time)}};
}

const Notice& NoticeBoard::post(double now, NoticeBox box, NoticeOutcome outcome,
                                std::string message) {
  Notice n;
  n.id = nextId_++;
  n.seq = ++seq_;
  n.box = box;
  n.outcome = outcome;
  n.message = std::move(message);
  n.time = now;
  notices_.push_back(std::move(n));
  if (notices_.size() > kKept) notices_.pop_front();
  return notices_.back();
}

bool NoticeBoard::update(std::uint64_t id, double now, NoticeOutcome outcome, std::string message) {
  for (Notice& n : notices_) {
    if (n.id != id) continue;
    n.seq = ++seq_;
    n.outcome = outcome;
    n.message = std::move(message);
    n.time = now;
    return true;
  }
  return false;
}

const Notice* NoticeBoard::find(std::uint64_t id) const {
  for (const Notice& n : notices_) {
    if (n.id == id) return &n;
  }
  return nullptr;
}

const Notice* NoticeBoard::newest(NoticeBox box) const {
  for (auto it = notices_.rbegin(); it != notices_.rend(); ++it) {
    if (it->box == box) return &*it;
  }
  return nullptr;
}

nlohmann::json NoticeBoard::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const NoticeBox box : {NoticeBox::kCommand, NoticeBox::kParameters}) {
    const Notice* n = newest(box);
    j[toString(box)] = n ? n->toJson() : nlohmann::json();
  }
  return j;
}

}  // namespace vsr::console
