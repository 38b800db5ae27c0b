// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/participant.h"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <string_view>
#include <system_error>
#include <utility>

namespace vsr::transport {
namespace {

constexpr int kMaxDomainId = 232;

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n'))
    s.remove_suffix(1);
  return std::string(s);
}

const char* cycloneUri() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return (uri != nullptr && *uri != '\0') ? uri : nullptr;
}

}  // namespace

// One Cyclone domain per id, created with our configuration and shared by the participants of
// this process; deleted with the last of them.
struct Participant::DomainRef {
  dds_entity_t handle = 0;
  int id = 0;
  std::string config;
  ~DomainRef() {
    if (handle > 0) dds_delete(handle);
  }
};

namespace {

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void DomainOptions::validate() const {
  if (domainId < -1 || domainId > kMaxDomainId) {
    throw InvalidArgument("DomainOptions.domainId = " + std::to_string(domainId) +
                          " is outside -1 .. " + std::to_string(kMaxDomainId));
  }
}

int DomainOptions::resolvedDomainId() const {
  validate();
  if (domainId >= 0) return domainId;
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  const std::string_view text(env);
  int id = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id < 0 || id > kMaxDomainId) {
    throw InvalidArgument("ROS_DOMAIN_ID = '" + std::string(text) +
                          "' is not a domain id in 0 .. " + std::to_string(kMaxDomainId));
  }
  return id;
}

void checkCycloneUri() {
  const char* uri = cycloneUri();
  if (uri == nullptr) return;
  const std::string_view all(uri);
  std::size_t start = 0;
  while (start <= all.size()) {
    std::size_t comma = all.find(',', start);
    if (comma == std::string_view::npos) comma = all.size();
    std::string item = trim(all.substr(start, comma - start));
    start = comma + 1;
    if (item.empty() || item.front() == '<') continue;  // inline XML
    if (item.rfind("file://", 0) == 0) item = item.substr(7);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(item, ec)) {
      throw DdsError(
          "CYCLONEDDS_URI names '" + item + "', which " +
          (std::filesystem::exists(item, ec) ? "is not a regular file" : "does not exist") +
          " (CYCLONEDDS_URI='" + std::string(all) +
          "'; unset it to use vsrover's built-in loopback configuration)");
    }
  }
}

std::string configurationSummary(const DomainOptions& options) {
  if (!options.config.empty()) return "configuration given by the program";
  if (const char* uri = cycloneUri()) return "CYCLONEDDS_URI=" + std::string(uri);
  return "built-in loopback configuration (interface lo, unicast peer 127.0.0.1, no multicast)";
}

Participant::Participant(const DomainOptions& options) {
  const int id = options.resolvedDomainId();
  domainId_ = id;
  const bool useEnv = options.config.empty() && cycloneUri() != nullptr;
  if (useEnv) {
    checkCycloneUri();
  } else {
    const std::string& xml = options.config.empty() ? loopbackConfig() : options.config;
    static std::map<int, std::weak_ptr<DomainRef>> registry;
    const std::lock_guard<std::mutex> lock(registryMutex());
    std::shared_ptr<DomainRef> ref = registry[id].lock();
    if (ref && ref->config != xml) {
      throw DdsError("DDS domain " + std::to_string(id) +
                     " already exists in this process with another configuration");
    }
    if (!ref) {
      const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(id), xml.c_str());
      if (d < 0) {
        throw DdsError(
            "dds_create_domain(" + std::to_string(id) + ") with the " +
            (options.config.empty() ? std::string("built-in loopback") : std::string("given")) +
            " configuration failed: " + dds_strretcode(d) +
            (d == DDS_RETCODE_PRECONDITION_NOT_MET
                 ? " (the domain already exists in this process, created elsewhere)"
                 : ""));
      }
      ref = std::make_shared<DomainRef>();
      ref->handle = d;
      ref->id = id;
      ref->config = xml;
      registry[id] = ref;
    }
    domain_ = std::move(ref);
  }
  handle_ = dds_create_participant(static_cast<dds_domainid_t>(id), nullptr, nullptr);
  if (handle_ < 0) {
    const dds_entity_t rc = handle_;
    handle_ = 0;
    domain_.reset();
    throw DdsError("dds_create_participant(domain " + std::to_string(id) + ") failed: " +
                   dds_strretcode(rc) + "; configuration: " + configurationSummary(options));
  }
}

Participant::~Participant() {
  if (handle_ > 0) dds_delete(handle_);
  if (domain_) {
    const std::lock_guard<std::mutex> lock(registryMutex());
    domain_.reset();
  }
}

Participant::Participant(Participant&& other) noexcept
    : domain_(std::move(other.domain_)),
      handle_(std::exchange(other.handle_, 0)),
      domainId_(other.domainId_) {}

Participant& Participant::operator=(Participant&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    {
      const std::lock_guard<std::mutex> lock(registryMutex());
      domain_ = std::move(other.domain_);
    }
    handle_ = std::exchange(other.handle_, 0);
    domainId_ = other.domainId_;
  }
  return *this;
}

}  // namespace vsr::transport
