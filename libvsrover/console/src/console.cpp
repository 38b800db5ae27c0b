// SPDX-License-Identifier: GPL-2.0-or-later
// The console: the link's two delay lines between the DDS side and the view of the rover, and
// what the page reads.
#include "vsrover/console/console.h"

#include <exception>
#include <utility>
#include <vector>

#include "console_impl.h"
#include "jpeg.h"
#include "json_number.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/transport/topics.h"

namespace vsr::console {
using detail::num;
using nlohmann::json;

void ConsoleOptions::validate() const {
  link.validate();
  transport::validateNamespace(ns);
  if (!worldNs.empty()) transport::validateNamespace(worldNs);
  if (!(imageRate >= 0.1 && imageRate <= 30.0)) {
    throw InvalidArgument("console image_rate " + formatFixed(imageRate, 2) +
                          " Hz is outside 0.1 .. 30 Hz");
  }
  if (jpegQuality < 10 || jpegQuality > 100) {
    throw InvalidArgument("console jpeg_quality " + std::to_string(jpegQuality) +
                          " is outside 10 .. 100");
  }
  if (historyLimit < 100 || historyLimit > 100000) {
    throw InvalidArgument("console history_limit " + std::to_string(historyLimit) +
                          " is outside 100 .. 100000");
  }
}

json CommandReceipt::toJson() const {
  return {{"queued", queued}, {"message", message}, {"due", num(due)}, {"notice", notice.toJson()}};
}

Console::Impl::Impl(const transport::Participant& participant, const ConsoleOptions& options)
    : link(participant, options),
      uplink(options.link.uplink),
      downlink(options.link.downlink),
      view(options.historyLimit) {}

CommandReceipt Console::Impl::queue(const std::string& label, std::optional<NoticeBox> box,
                                    std::function<void(std::uint64_t)> send) {
  const double t = link.now();
  CommandReceipt r;
  r.queued = true;
  r.due = t + uplink.delay();
  r.message =
      label + (uplink.delay() > 0.0
                   ? ": on the uplink, reaches the rover at t = " + formatFixed(r.due, 1) + " s"
                   : ": sent");
  view.log(t, "console", r.message);
  if (box) r.notice = view.notices().post(t, *box, NoticeOutcome::kPending, r.message);
  uplink.push(t, Uplinked{label, r.notice.id, std::move(send)});
  return r;
}

CommandReceipt Console::Impl::refused(NoticeBox box, const std::string& message) {
  const double t = link.now();
  CommandReceipt r;
  r.message = message;
  view.log(t, "console", message);
  r.notice = view.notices().post(t, box, NoticeOutcome::kRefused, message);
  return r;
}

Console::Console(const transport::Participant& participant, const ConsoleOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(participant, options);
}

Console::~Console() = default;

void Console::poll() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& m = *impl_;
  m.link.receive(m.downlink);
  const double now = m.link.now();
  m.downlink.release(now, [&](Down&& d, double) { m.view.deliver(std::move(d), now); });
  std::vector<Uplinked> due;
  m.uplink.release(now, [&](Uplinked&& u, double) { due.push_back(std::move(u)); });
  for (Uplinked& u : due) {
    std::string failure;
    try {
      u.send(u.notice);
    } catch (const vsr::Exception& e) {
      failure = e.what();  // the library's own messages name the problem
    } catch (const std::exception&) {
      failure = "the DDS write failed";  // no library internals on the page
    }
    if (failure.empty()) {
      m.view.log(now, "link", u.label + ": reached the rover");
      if (u.notice != 0) {
        m.view.notices().update(u.notice, now, NoticeOutcome::kPending,
                                u.label + ": reached the rover, waiting for its answer");
      }
    } else {
      m.view.log(now, "link", u.label + ": could not be sent: " + failure);
      if (u.notice != 0) {
        m.view.notices().update(u.notice, now, NoticeOutcome::kRefused,
                                u.label + ": could not be sent: " + failure);
      }
    }
  }
}

double Console::now() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->link.now();
}

json Console::truth() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->view.truthJson();
}

json Console::state(double since) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const Impl& m = *impl_;
  json s = m.view.toJson(since);
  s["time"] = num(m.link.now());
  s["sim_clock"] = m.link.simulated();
  json up = json::array();
  for (const auto& e : m.uplink.entries()) {
    up.push_back({{"label", e.item.label}, {"sent", e.entered}, {"due", e.due}});
  }
  s["link"] = {{"uplink_delay", m.uplink.delay()},
               {"downlink_delay", m.downlink.delay()},
               {"uplink", up},
               {"downlink_items", m.downlink.size()}};
  s["emergency_stop"] = m.emergency;
  return s;
}

std::string Console::imageJpeg(std::uint64_t* seq, double* stamp) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (seq) *seq = impl_->view.imageSeq();
  if (stamp) *stamp = impl_->view.image().stamp;
  return impl_->view.image().jpeg;
}

std::string Console::templateJpeg() const {
  std::optional<TemplateWindow> w;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    w = impl_->view.templateWindow();
  }
  // Decoded and cropped outside the lock: the DDS side keeps going meanwhile.
  return w ? detail::cropJpeg(w->jpeg, w->u, w->v, w->width, w->height) : std::string();
}

std::string Console::panoramaJpeg(std::size_t index) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const std::vector<DownPanorama>& p = impl_->view.panorama();
  return index < p.size() ? p[index].jpeg : std::string();
}

}  // namespace vsr::console
