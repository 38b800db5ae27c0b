// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/parameters.h"

#include <chrono>
#include <exception>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "vsrover/transport/topics.h"

namespace vsr::transport {
namespace {

ParameterAnswer toAnswer(const ParameterStatusMsg& m) {
  return ParameterAnswer{m.revision, m.accepted, toString(m.message), toString(m.effective_yaml)};
}

}  // namespace

ParameterServer::ParameterServer(const Participant& participant, std::string_view ns,
                                 std::string_view node, Apply apply, const std::string& initialYaml,
                                 EventHandler events)
    : node_(node),
      apply_(std::move(apply)),
      events_(std::move(events)),
      setTopic_(participant, parametersTopic(ns, node)),
      statusTopic_(participant, parameterStatusTopic(ns, node)),
      reader_(participant, setTopic_, latchedQos()),
      writer_(participant, statusTopic_, latchedQos()) {
  answer(ParameterAnswer{0, true, "", initialYaml});
}

void ParameterServer::answer(const ParameterAnswer& a) {
  last_ = a;
  Owned<ParameterStatusMsg> m;
  m->header.stamp = toTimeMsg(realtimeNow());
  setString(m->header.frame_id, node_);
  m->revision = a.revision;
  m->accepted = a.accepted;
  setString(m->message, a.message);
  setString(m->effective_yaml, a.effectiveYaml);
  writer_.write(*m);
}

int ParameterServer::process() {
  struct Set {
    std::uint32_t revision;
    std::string yaml;
  };
  std::vector<Set> sets;
  reader_.take([&](const ParametersMsg& m, const SampleMeta&) {
    sets.push_back(Set{m.revision, toString(m.yaml)});
  });
  for (const Set& s : sets) {
    if (s.revision != 0 && s.revision == applied_) continue;  // the same set again
    ParameterAnswer a;
    a.revision = s.revision;
    std::string refusal;
    try {
      const config::Node root =
          config::parse(s.yaml, setTopic_.name() + " revision " + std::to_string(s.revision));
      a.effectiveYaml = apply_(root);
      a.accepted = true;
    } catch (const Exception& e) {
      refusal = e.what();
    } catch (const YAML::Exception& e) {
      // What config::Node does not catch itself (an Apply that reads the yaml-cpp node).
      refusal = "the set could not be applied: " + e.msg + " (line " +
                std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) +
                ")";
    } catch (const std::exception& e) {
      // Last resort: a process never exits on a message. The set is refused with what went
      // wrong; the parameters in force are those before it.
      refusal = std::string("the set could not be applied: ") + e.what();
    } catch (...) {
      refusal = "the set could not be applied: an exception of unknown type";
    }
    if (a.accepted) {
      applied_ = s.revision;
      ++acceptedCount_;
      if (events_) {
        events_(EventLevel::kInfo, "parameters revision " + std::to_string(s.revision) +
                                       " accepted on " + setTopic_.name());
      }
    } else {
      a.message = refusal;
      a.effectiveYaml = last_.effectiveYaml;
      ++refusedCount_;
      if (events_) {
        events_(EventLevel::kWarning, "parameters revision " + std::to_string(s.revision) +
                                          " refused on " + setTopic_.name() + " (" +
                                          std::to_string(refusedCount_) +
                                          " refused so far): " + refusal);
      }
    }
    answer(a);
  }
  return static_cast<int>(sets.size());
}

ParameterClient::ParameterClient(const Participant& participant, std::string_view ns,
                                 std::string_view node)
    : setTopic_(participant, parametersTopic(ns, node)),
      statusTopic_(participant, parameterStatusTopic(ns, node)),
      writer_(participant, setTopic_, latchedQos()),
      reader_(participant, statusTopic_, latchedQos()) {}

void ParameterClient::drain() {
  reader_.take([&](const ParameterStatusMsg& m, const SampleMeta&) { latest_ = toAnswer(m); });
}

std::optional<ParameterAnswer> ParameterClient::latest(double timeoutSeconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (true) {
    drain();
    if (latest_) return latest_;
    if (std::chrono::steady_clock::now() >= end) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::optional<ParameterAnswer> ParameterClient::set(const std::string& yaml,
                                                    double timeoutSeconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  // Samples written before the process's reader matched would be lost to it (transient-local
  // keeps the latest for late joiners, but only once matched): wait for the match first.
  if (!writer_.waitForReaders(1, timeoutSeconds)) return std::nullopt;
  latest(std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count());
  std::uint32_t revision = written_ + 1;
  if (latest_ && latest_->revision >= revision) revision = latest_->revision + 1;
  written_ = revision;
  Owned<ParametersMsg> m;
  m->header.stamp = toTimeMsg(realtimeNow());
  m->revision = revision;
  setString(m->yaml, yaml);
  writer_.write(*m);
  while (true) {
    drain();
    if (latest_ && latest_->revision == revision) return latest_;
    if (std::chrono::steady_clock::now() >= end) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace vsr::transport
