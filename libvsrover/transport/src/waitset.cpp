// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/waitset.h"

#include <cmath>

namespace vsr::transport {

WaitSet::WaitSet(const Participant& participant) {
  const dds_entity_t ws = dds_create_waitset(participant.handle());
  checkDds(ws, "dds_create_waitset", "");
  waitset_ = Entity(ws);
  const dds_entity_t gc = dds_create_guardcondition(participant.handle());
  checkDds(gc, "dds_create_guardcondition", "");
  guard_ = Entity(gc);
  checkDds(dds_waitset_attach(ws, gc, gc), "dds_waitset_attach (guard condition)", "");
}

void WaitSet::attach(dds_entity_t entity) {
  checkDds(dds_waitset_attach(waitset_.handle(), entity, entity), "dds_waitset_attach", "");
}

void WaitSet::detach(dds_entity_t entity) {
  dds_waitset_detach(waitset_.handle(), entity);
}

int WaitSet::wait(double timeoutSeconds) {
  double t = std::isfinite(timeoutSeconds) ? timeoutSeconds : 0.0;
  t = t < 0.0 ? 0.0 : (t > 3600.0 ? 3600.0 : t);
  dds_attach_t triggered[16];
  const dds_return_t n = dds_waitset_wait(waitset_.handle(), triggered, 16, toDuration(t));
  checkDds(n, "dds_waitset_wait", "");
  bool woken = false;
  dds_take_guardcondition(guard_.handle(), &woken);
  return static_cast<int>(n);
}

void WaitSet::wake() {
  dds_set_guardcondition(guard_.handle(), true);
}

}  // namespace vsr::transport
